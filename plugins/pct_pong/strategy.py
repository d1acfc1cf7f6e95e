"""Where to hit the ball: a model of Pong's computer opponent and a table of shots.

Pong's paddle sends the ball back with a vertical speed set by *where* it is
hit (the contact offset ``d`` = ball top - paddle top): the top edge of the
paddle sends it steeply up, the bottom edge steeply down, the middle straight.
The computer opponent follows the ball's y with a speed limit (about 1.75
px/frame: 2 px a frame, one frame in eight without moving), so a ball sent at
2 px/frame slowly outruns it. It still returns every shot that reaches it
soon after a wall bounce (the bounce brings the ball back towards it), so
whether a steep shot wins depends on where it is hit from.

:func:`opponent_margin` plays the ball and the opponent forward, frame by
frame, from our contact to the opponent's column and returns by how many
pixels the opponent misses (negative: it reaches the ball). :class:`ShotTable`
evaluates that once, when the perceiver is built, for every contact row and
each candidate shot, so that the perceiver reports every shot's margin with a
list look-up per step. Which shot to play is not chosen here: that is the
hierarchy's ``shot`` unit.

Everything is in pixels and emulator frames of the full 210x160 frame; the
numbers come from the perceiver's parameters.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

from pct_perception.trajectory import reflect

__all__ = ["INFEASIBLE", "OpponentModel", "Shot", "ShotTable", "opponent_margin"]

INFEASIBLE = -1000.0
"""The margin of a shot our paddle cannot reach (it would have to leave the field)."""


@dataclass(frozen=True, slots=True)
class OpponentModel:
    """The opponent paddle and the field, for :func:`opponent_margin`."""

    speed: float
    """Opponent's mean speed, px per frame."""
    aim: float
    """Opponent's paddle top minus the ball top when it has caught up (px)."""
    paddle_height: int
    ball_height: int
    wall_top: float
    """Reflection line of the ball's top row at the top wall."""
    wall_bottom: float
    """Reflection line of the ball's top row at the bottom wall."""
    frames: int
    """Frames from our contact until the ball reaches the opponent's column."""
    reach_frames: int = 0
    """Further frames during which the opponent can still meet the ball past its column (its
    paddle is several px wide): the shot is returned if the paddle meets the ball in any of them."""


def opponent_margin(ball_top: float, vy: float, model: OpponentModel,
                    opponent_top: float | None = None) -> float:
    """Pixels by which the opponent misses a ball leaving our paddle at ``ball_top`` with ``vy``.

    ``vy`` is px per frame (+ is down). The opponent starts at ``opponent_top``
    (default: caught up with the ball, which is where it usually is when we hit)
    and each frame moves towards ``ball top + aim`` by at most ``speed``. The
    result is the gap between the ball and the paddle when the ball reaches
    the opponent's column: > 0 means a miss (our point), <= 0 a return. With
    ``model.reach_frames`` > 0 it is the smallest gap over those further frames
    as well (the opponent returns the ball if it meets it in any of them).
    """
    lo, hi = model.wall_top, model.wall_bottom
    o = ball_top + model.aim if opponent_top is None else opponent_top
    speed = model.speed
    b = ball_top
    frames = model.frames
    gap = math.inf if frames > 0 else max(o - (b + model.ball_height - 1),
                                          b - (o + model.paddle_height - 1))
    for k in range(1, frames + model.reach_frames + 1):
        b = reflect(ball_top + vy * k, lo, hi)
        step = b + model.aim - o
        o += speed if step > speed else -speed if step < -speed else step
        if k >= frames:
            above = o - (b + model.ball_height - 1)   # ball passes above the paddle
            below = b - (o + model.paddle_height - 1)  # ball passes below it
            gap = min(gap, max(above, below))
    return gap


@dataclass(frozen=True, slots=True)
class Shot:
    """One way of hitting the ball: the contact offset to aim at and its outgoing speed."""

    name: str
    offset: float
    """Aimed contact offset: ball top - paddle top (px)."""
    vy: float
    """Vertical speed the ball leaves with, px per frame (+ is down)."""


class ShotTable:
    """For each contact row of the ball's top: by how much the opponent misses each shot.

    A table of predictions, not a choice: which shot to play is chosen by the
    hierarchy (a ``choose`` unit fed the margins, see ``hierarchies/pong.yaml``).
    """

    def __init__(self, shots: list[Shot], model: OpponentModel, lo: int, hi: int,
                 paddle_top_range: tuple[float, float] = (-math.inf, math.inf)) -> None:
        if not shots:
            raise ValueError("need at least one shot")
        if hi < lo:
            raise ValueError("need lo <= hi")
        self.shots = shots
        self.lo, self.hi = lo, hi
        self.margins: list[list[float]] = [
            list(row) for row in _margins(tuple(shots), model, lo, hi, *paddle_top_range)]
        """``margins[row - lo][i]``: the opponent's miss margin for ``shots[i]``."""

    def row_margins(self, ball_top: float) -> list[float]:
        """Every shot's margin for a contact with the ball's top at ``ball_top``."""
        row = math.floor(ball_top + 0.5)
        row = self.lo if row < self.lo else self.hi if row > self.hi else row
        return self.margins[row - self.lo]

    def margin(self, ball_top: float, shot: int) -> float:
        """The opponent's miss margin for ``shot`` at a contact with the ball's top at ``ball_top``."""
        return self.row_margins(ball_top)[shot]


@lru_cache(maxsize=16)
def _margins(shots: tuple[Shot, ...], model: OpponentModel, lo: int, hi: int, low: float,
             high: float) -> tuple[tuple[float, ...], ...]:
    """:class:`ShotTable`'s margins: a pure function of its arguments, computed once per
    process for each distinct table (about 0.07 s; every Pong perceiver builds one)."""
    return tuple(tuple(opponent_margin(float(row), s.vy, model)
                       if low <= row - s.offset <= high else INFEASIBLE for s in shots)
                 for row in range(lo, hi + 1))
