"""Pong's look-ahead: the ``opponent_margin`` forward model and the state it reads.

The Pong perceiver reports the state ``ball_crossing`` (:class:`CrossingState`): where the
ball's top will cross our paddle's column, and what is known of the field and the opponent
(:class:`pct_pong.strategy.OpponentModel`: its speed and aim, the walls, the travel time).
The forward model ``opponent_margin`` scores a shot (an aimed contact offset and the speed the
ball leaves with, from its ``shots`` parameter) by how many px the opponent would miss it
(:func:`pct_pong.strategy.opponent_margin`, tabulated once per field by
:class:`~pct_pong.strategy.ShotTable`). A spec's look-ahead names each candidate shot by its
index in ``shots``; the core writes the margins, and a ``choose`` switch picks::

    lookahead:
      shot:
        model: opponent_margin
        params: {shots: [{offset: 6, vy: 0}, {offset: 2, vy: -2}, {offset: 9.5, vy: 2}]}
        candidates: {middle: 0, top_edge: 1, bottom_edge: 2}

``shot.<candidate>`` is then exactly the perceiver's ``shot_margin_<i>`` for the same shots.
The shipped Pong specs read ``shot_margin_<i>`` (a look-up the perceiver makes anyway; the
look-ahead adds a few microseconds a step).
"""

from __future__ import annotations

from collections.abc import Sequence

from pydantic import BaseModel, ConfigDict, Field

from pct_core.api import EnvInfo, ForwardModelEntry
from pct_pong.strategy import INFEASIBLE, OpponentModel, Shot, ShotTable

STATE = "ball_crossing"
"""The kind of state the Pong perceiver reports for the model."""
STATES = {STATE: "where the ball's top will cross our paddle's column (px), the walls, the "
          "rows our paddle's top can reach, and the opponent's speed and aim "
          "(pct_pong.shots.CrossingState)"}


class CrossingState:
    """What the Pong perceiver reports for ``opponent_margin``: one object, updated in place."""

    __slots__ = ("crossing_top", "opponent", "rows", "paddle_top_range")

    def __init__(self, opponent: OpponentModel, rows: tuple[int, int],
                 paddle_top_range: tuple[float, float]) -> None:
        self.crossing_top = 0.0
        """The ball's top row where it will cross our paddle's column (predicted, px)."""
        self.opponent = opponent
        self.rows = rows
        """The first and last ball-top rows of contact tabulated (the walls)."""
        self.paddle_top_range = paddle_top_range
        """The lowest and highest top row our paddle can reach."""


class ModelShot(BaseModel):
    """One shot the model scores: aim at this contact offset, the ball leaves at this speed."""

    model_config = ConfigDict(extra="forbid", frozen=True, strict=True, allow_inf_nan=False)

    offset: float = Field(description="ball top - paddle top at contact (px)")
    vy: float = Field(description="outgoing vertical speed (px per frame, + is down)")


class OpponentMarginParams(BaseModel):
    """Parameters of the ``opponent_margin`` forward model."""

    model_config = ConfigDict(extra="forbid", frozen=True, strict=True, allow_inf_nan=False)

    shots: list[ModelShot] = Field(min_length=1, max_length=16, description="the shots a "
                                   "candidate names by index (0 the first)")


class OpponentMargin:
    """The forward model: by how many px the opponent misses the shot a plan starts with
    (-1000 for a shot our paddle cannot reach, or an index beyond ``shots``)."""

    def __init__(self, shots: list[Shot]) -> None:
        self.shots = shots
        self._field: tuple | None = None
        self._table: ShotTable | None = None
        """The shot table of the last field seen (one per perceiver, in practice)."""

    def situation(self, state: CrossingState, horizon: int) -> list[float]:
        """Every shot's margin at the predicted crossing (always something to score)."""
        field = (state.opponent, state.rows, state.paddle_top_range)
        table = self._table
        if table is None or field != self._field:  # a tuple of the same objects: cheap
            table = self._table = ShotTable(self.shots, state.opponent, *state.rows,
                                            paddle_top_range=state.paddle_top_range)
            self._field = field
        return table.row_margins(state.crossing_top)

    def score(self, situation: list[float], plan: tuple[int, ...]) -> float:
        """The margin of shot ``plan[0]`` (later steps do not change it)."""
        shot = plan[0]
        return situation[shot] if 0 <= shot < len(situation) else INFEASIBLE

    def score_plans(self, situation: list[float], plans: Sequence[tuple[int, ...]]
                    ) -> list[float]:
        """:meth:`score` of each plan, in one call (the core's batch form, for speed)."""
        n = len(situation)
        return [situation[plan[0]] if 0 <= plan[0] < n else INFEASIBLE for plan in plans]


def make_forward_model(params: OpponentMarginParams, env: EnvInfo) -> OpponentMargin:
    """The registered factory of ``opponent_margin``."""
    return OpponentMargin([Shot(str(i), s.offset, s.vy) for i, s in enumerate(params.shots)])


FORWARD_MODEL = ForwardModelEntry(
    name="opponent_margin",
    summary="px by which Pong's opponent misses a shot (an aimed contact offset and outgoing "
            "speed), from a model of its limited speed; -1000 for a shot out of reach",
    state=STATE,
    factory=make_forward_model,
    params_model=OpponentMarginParams,
)
