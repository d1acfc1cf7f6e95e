"""Pong's catch look-ahead: the ``paddle_window`` forward model and the state it reads.

Under sticky actions one press moves Pong's paddle 15-27 px (21 on average) against a window
of about 19 px in which the game meets the ball, so where the paddle will be in the frames of
contact depends on the presses of the last steps and on the sticky frames that delayed them
(docs/games.md, "Pong in detail"). The same two parts as Breakout's catch:

* :class:`PaddleCrossingState` is what *is*: the presses the agent made (its efference copy,
  :class:`pct_perception.paddle_contact.PaddleHistory`) and our paddle's top rows seen after
  them, and where and when the approaching ball will cross our paddle's column. The Pong
  perceiver reports it (kind ``paddle_crossing``) and chooses nothing.
* :class:`PaddleWindow` is the forward model: the chance that a plan of presses (one per step)
  has the paddle's top within the window of the ball's top in some frame of contact, from the
  paddle's two-stage response to sticky presses
  (:class:`pct_perception.paddle_response.PaddleResponse`, the model Breakout's
  ``paddle_response`` uses) and the ball's straight path over the last frames. The chances
  themselves come from :class:`pct_perception.paddle_contact.PaddleContact` (the same scoring,
  Python or compiled kernel); only what a frame of contact is differs.

What was measured (throw-away scripts; the RAM as the oracle only): the paddle's hidden
set-point moves 6 px a frame of a held button (3 in the first) and the drawn paddle closes half
its gap every second frame, so one step's press moves it 21 px. The one-frame model that
predicts the perceived paddle a step ahead best (mean error 0.8 px over 424 steps of random
presses, no sticky frames) moves the set-point 5.5 px a frame and closes 0.4 of the gap. A
paddle held still meets a ball rising at 2 px a frame from offset (ball top - paddle top, where
the ball's left column reaches ``contact_x``) -2 to about 17, a falling one from -9 or less to
13-14 (docs/games.md, "Pong in detail"); a window of -2 to 13.5 px over that frame and the
two after it gives -2 to 17.5 and -6 to 13.5 (the falling ball's window kept narrower at its
top end).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator

from pct_core.api import EnvInfo, ForwardModelEntry
from pct_perception.paddle_contact import PaddleContact, PaddleHistory
from pct_perception.paddle_response import PaddleResponse

STATE = "paddle_crossing"
"""The kind of state the Pong perceiver reports for the model."""
STATES = {STATE: "our paddle's presses made (as the agent reports them) and top rows seen, and "
          "where (ball top, px), when (steps) and how fast (px per step) the approaching ball "
          "will cross our paddle's column (pct_pong.contact.PaddleCrossingState)"}


class PaddleCrossingState:
    """What the Pong perceiver reports for :class:`PaddleWindow`: one object, updated in place
    each frame."""

    __slots__ = ("history", "approaching", "crossing_top", "steps_to_crossing", "crossing_vy",
                 "paddle_top_range")

    def __init__(self, history: PaddleHistory, paddle_top_range: tuple[float, float]) -> None:
        self.history = history
        self.approaching = False
        """True while the ball is in play and moves towards our paddle."""
        self.crossing_top = 0.0
        """The ball's top row where its left column will reach our paddle's (px)."""
        self.steps_to_crossing = 0.0
        """Steps until then."""
        self.crossing_vy = 0.0
        """The ball's vertical velocity then (px per step, + is down)."""
        self.paddle_top_range = paddle_top_range
        """The lowest and highest top row our paddle can reach."""


class PaddleWindowParams(BaseModel):
    """Parameters of the ``paddle_window`` forward model (defaults: Pong's, measured)."""

    model_config = ConfigDict(extra="forbid", frozen=True, strict=True, allow_inf_nan=False)

    step_px: float = Field(5.5, gt=0, description="px the paddle's set-point moves up per "
                           "frame of a held RIGHT (down for LEFT)")
    follow: float = Field(0.4, gt=0, le=1, description="share of its gap to the set-point "
                          "the drawn paddle closes each frame")
    window: tuple[float, float] = Field((-2.0, 13.5), strict=False, description="ball top - "
                                        "paddle top (px) at which a frame of contact meets "
                                        "the ball, lowest and highest")
    margin: float = Field(1.0, ge=0, description="px kept inside both ends of the window "
                          "(the prediction's error)")
    contact_frames: int = Field(3, ge=1, le=8, description="frames of contact: the one in "
                                "which the ball's left column reaches our paddle's, and the "
                                "ones after it")
    sticky: float | None = Field(None, ge=0, lt=1, description="the chance that a frame "
                                 "repeats the previous input; null: the environment's "
                                 "repeat_action_probability (ALE v5: 0.25)")
    max_delay: int = Field(4, ge=0, le=16, description="longest sticky delay of a change "
                           "considered (frames)")
    motion_sigma: float = Field(2.0, gt=0, description="px: spread of a step's seen motion "
                                "around the model's, for weighing past delays")
    min_probability: float = Field(1e-4, ge=0, lt=1, description="paths less likely than "
                                   "this are dropped")
    kernel: Literal["python", "numba"] = Field(
        "python", description="python: plain Python (no extra dependency); numba: the same "
        "chances, bit for bit, from a compiled kernel (pip install 'pctagent[fast]')")

    @model_validator(mode="after")
    def _window_wide_enough(self) -> PaddleWindowParams:
        low, high = self.window
        if high - low <= 2 * self.margin:
            raise ValueError(f"window {list(self.window)} must be more than 2 x margin "
                             f"({self.margin}) wide")
        return self


Situation = tuple
"""What :class:`PaddleContact` scores: (history, targets per frame, reach, low, high)."""


class PaddleWindow:
    """The forward model: the chance (0..1) that a plan of presses meets the ball.

    Positions are our paddle's top rows; a frame of contact is met when the top is within
    ``reach`` of that frame's target (the window's middle below the ball's top)."""

    def __init__(self, contact: PaddleContact, params: PaddleWindowParams) -> None:
        self.contact = contact
        self.frameskip = contact.response.frameskip
        low, high = params.window
        self.centre = (low + high) / 2.0
        """Ball top - paddle top at the window's middle."""
        self.reach = (high - low) / 2.0 - params.margin
        self.contact_frames = params.contact_frames

    def targets(self, state: PaddleCrossingState, horizon: int) -> list[float | None] | None:
        """The paddle top wanted in each frame of the next ``horizon`` steps (None in the
        frames that are not of contact); None when no frame of contact is within them."""
        if not state.approaching:
            return None
        frames = self.frameskip * horizon
        first = int(round(state.steps_to_crossing * self.frameskip))  # frames until contact
        if first > frames:
            return None
        vy = state.crossing_vy / self.frameskip
        out: list[float | None] = [None] * frames
        for j in range(self.contact_frames):
            frame = max(first, 1) + j  # the position after that frame is path index frame - 1
            if frame > frames:
                break
            out[frame - 1] = state.crossing_top + vy * j - self.centre
        return out

    def situation(self, state: PaddleCrossingState, horizon: int) -> Situation | None:
        """The frames of contact within ``horizon`` steps and the paddle's history; None unless
        the approaching ball reaches our column within them."""
        targets = self.targets(state, horizon)
        if targets is None:
            return None
        contact = self.contact
        history = contact.response.states(list(state.history.done), list(state.history.seen))
        low, high = state.paddle_top_range
        return contact.situation_of(history, targets, self.reach, low, high)

    def score(self, situation: Situation, plan: tuple[int, ...]) -> float:
        """The chance that some frame of contact finds the ball in the window."""
        return self.contact.score(situation, plan)

    def score_plans(self, situation: Situation, plans: Sequence[tuple[int, ...]]) -> list[float]:
        """:meth:`score` of each plan, in order (with the numba kernel in one call)."""
        return self.contact.score_plans(situation, plans)


def make_forward_model(params: PaddleWindowParams | None, env: EnvInfo) -> PaddleWindow:
    """The registered factory of ``paddle_window``."""
    p = params or PaddleWindowParams()
    sticky = p.sticky
    if sticky is None:
        sticky = env.repeat_action_probability if env is not None else 0.0
    frameskip = max(1, env.frameskip) if env is not None else 4
    # RIGHT (+1) moves Pong's paddle up: towards smaller rows.
    response = PaddleResponse(-p.step_px, p.follow, frameskip, sticky, max_delay=p.max_delay,
                              motion_sigma=p.motion_sigma, min_probability=p.min_probability)
    return PaddleWindow(PaddleContact(response, p.kernel == "numba"), p)


FORWARD_MODEL = ForwardModelEntry(
    name="paddle_window",
    summary="the chance (0..1) that a plan of presses has Pong's paddle where the game meets "
            "the ball: the paddle's lagging response to sticky presses against the window of "
            "contact offsets",
    state=STATE,
    factory=make_forward_model,
    params_model=PaddleWindowParams,
)

__all__ = ["FORWARD_MODEL", "STATE", "STATES", "PaddleCrossingState", "PaddleWindow",
           "PaddleWindowParams", "make_forward_model"]
