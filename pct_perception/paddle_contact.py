"""A lagging paddle meeting a ball: the state a perceiver reports, and the forward model.

At frameskip 4 one press moves Breakout's paddle 22-25 px against a catch window of +-6 or
+-8 px, and where the paddle is at the frames of contact depends on the presses of the last
two steps and on the sticky frames that delayed them (docs/results.md, "Breakout in
detail"). Two parts, kept apart:

* :class:`PaddleBallState` is what *is*: the presses the agent made (its efference copy,
  :class:`PaddleHistory`) and the paddle positions seen after them, the paddle's width, the
  ball's centre and velocity, and the field's geometry. A perceiver reports it and chooses
  nothing.
* :class:`PaddleContact` is the forward model: from that state, the chance that a plan of
  presses (one per step) finds the ball over the paddle in some frame of contact, using the
  paddle's two-stage response to sticky presses
  (:class:`pct_perception.paddle_response.PaddleResponse`) and the ball's straight path off
  the side walls. The look-ahead of pctagent's core searches the plans; the hierarchy picks.

What was measured (throw-away scripts, RAM as the oracle only): the ball is met in every
frame in which its centre is at or below ``contact_top`` and at most ``contact_bottom``, and
the ball's 2 columns overlap the paddle's (ball centre within +-w/2 of the paddle centre);
the drawn paddle's centre stays within ``left_min + (w-1)/2`` and ``left_max + (w-1)/2``.
"""

from __future__ import annotations

import functools
import math
from collections import deque
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from pct_perception import optional
from pct_perception.paddle_response import History, PaddleResponse

INSTALL = ("the compiled paddle_response kernel needs numba: pip install 'pctagent[fast]' (or "
           "kernel: python)")

HISTORY_STEPS = 8
"""Presses (and positions) remembered: enough for the paddle's lag to be forgotten."""

Ball = tuple[float, float, float, float]
"""A ball's centre x, y and velocity x, y per step (px, + is right and down)."""


def press_of(meaning: str) -> int:
    """+1 for an action that holds RIGHT, -1 for LEFT, 0 for any other."""
    if "RIGHT" in meaning:
        return 1
    if "LEFT" in meaning:
        return -1
    return 0


class PaddleHistory:
    """The paddle's recent presses (as the agent reports them) and positions (as seen)."""

    __slots__ = ("presses_of", "done", "seen", "noted")

    def __init__(self, action_meanings: Sequence[str], steps: int = HISTORY_STEPS) -> None:
        self.presses_of = [press_of(m) for m in action_meanings]
        self.done: deque[int] = deque(maxlen=steps)
        """The press of each step made, oldest first."""
        self.seen: deque[float] = deque(maxlen=steps + 1)
        """The paddle's position before the first of them and after each (the last: now)."""
        self.noted = 0

    def reset(self) -> None:
        """Forget the presses and positions (a new episode)."""
        self.done.clear()
        self.seen.clear()
        self.noted = 0

    def note_action(self, action: int) -> None:
        """The action the agent chose on the last frame (its press is what the paddle got)."""
        presses = self.presses_of
        self.noted = presses[action] if 0 <= action < len(presses) else 0

    def update(self, paddle_x: float) -> None:
        """A new frame, with the paddle at ``paddle_x``: the step since the last frame made the
        press noted (rest if none was)."""
        if self.seen:
            self.done.append(self.noted)
        self.noted = 0
        self.seen.append(paddle_x)


@dataclass(frozen=True)
class ContactGeometry:
    """Where a paddle can meet the ball (full-frame px, ball centre coordinates)."""

    contact_top: float
    """The ball's centre y in the first frame it can be met (its bottom touches the paddle)."""
    contact_bottom: float
    """The lowest ball centre y at which it is still met."""
    wall_left: float
    """The ball's centre x where it bounces off the left wall."""
    wall_right: float
    left_min: int
    """The paddle's leftmost left column (at the left wall)."""
    left_max: int
    """The paddle's rightmost left column (at the right wall)."""


class PaddleBallState:
    """What a perceiver reports for :class:`PaddleContact` (kind ``paddle_ball``): one object,
    updated in place each frame."""

    __slots__ = ("history", "geometry", "width", "ball")

    def __init__(self, history: PaddleHistory, geometry: ContactGeometry) -> None:
        self.history = history
        self.geometry = geometry
        self.width = 0
        """The paddle's width now (px)."""
        self.ball: Ball | None = None
        """The ball now, or None when it is not in play."""


Situation = tuple[History, list[float | None], float, float, float]
"""What the plans of one step are scored against: the paddle's history, the ball's x in each
frame it can be met (else None), the reach and the paddle centre's bounds."""


def compiled_kernel() -> Callable[..., float]:
    """The compiled hit probability (numba compiles it at its first call, or loads it from its
    on-disk cache); ImportError with what to install when numba is missing."""
    return optional.compiled("pct_perception._paddle_kernel", "hit_probability", INSTALL)


@dataclass(frozen=True)
class PaddleContact:
    """The forward model: the chance that a plan of presses meets the ball.

    With ``compiled`` the hit probability runs in a numba kernel on arrays
    (:mod:`pct_perception._paddle_kernel`), with the same numbers bit for bit.
    """

    response: PaddleResponse
    compiled: bool = False

    def __post_init__(self) -> None:
        if self.compiled:
            compiled_kernel()  # numba missing: the one-line ImportError now, not mid-episode

    def situation(self, state: PaddleBallState, horizon: int) -> Situation | None:
        """The ball's frames of contact within ``horizon`` steps and the paddle's history;
        None unless the ball descends into the paddle's rows within them."""
        ball = state.ball
        if ball is None or ball[3] <= 0:
            return None
        geometry = state.geometry
        frames = self.ball_frames(ball, geometry, horizon)
        if not any(meet for meet, _ in frames):
            return None
        width = state.width
        low = geometry.left_min + (width - 1) / 2.0
        high = geometry.left_max + (width - 1) / 2.0
        history = self.response.states(list(state.history.done), list(state.history.seen))
        targets = [bx if meet else None for meet, bx in frames]
        return self.situation_of(history, targets, width / 2.0, low, high)

    def situation_of(self, history: History, targets: list[float | None], reach: float,
                     low: float, high: float) -> Situation:
        """The situation :meth:`score` takes, from its parts: the paddle's history, the target
        position in each frame of contact (else None), the reach and the paddle's bounds (for
        a game whose frames of contact another model finds, e.g. Pong's ``paddle_window``)."""
        if self.compiled:
            return _CompiledSituation(history, targets, reach, low, high)  # type: ignore[return-value]
        return (history, targets, reach, low, high)

    def score(self, situation: Situation, plan: tuple[int, ...]) -> float:
        """The chance (0..1) that some frame of contact finds the ball over the paddle."""
        if self.compiled:
            return min(1.0, self._compiled_score(situation, plan))  # type: ignore[arg-type]
        history, targets, reach, low, high = situation
        return min(1.0, self.response.hit_probability(history, plan, targets, reach, low, high))

    def score_plans(self, situation: Situation, plans: Sequence[tuple[int, ...]]) -> list[float]:
        """:meth:`score` of each plan, in order (the look-ahead's every plan of a step); with
        ``compiled`` in one call of the kernel, the same numbers bit for bit."""
        if not self.compiled:
            return [self.score(situation, plan) for plan in plans]
        compiled: _CompiledSituation = situation  # type: ignore[assignment]
        response = self.response
        ends = {min(compiled.last_target + 1, response.frameskip * len(plan)) for plan in plans}
        if len(ends) != 1:  # plans of different lengths: one kernel call each
            return [self.score(situation, plan) for plan in plans]
        frames, chances, offsets = self._plans_arrays(tuple(plans), compiled.history.last,
                                                      ends.pop())
        scores = _batch_kernel()(compiled.weights, compiled.drawn, compiled.setpoints,
                                 compiled.history.seen, frames, chances, offsets,
                                 compiled.targets, compiled.reach, compiled.low, compiled.high,
                                 response.step_px, response.follow, response.min_probability)
        return [min(1.0, float(value)) for value in scores]

    @functools.lru_cache(maxsize=1024)  # noqa: B019 (the model is frozen and hashable)
    def _plans_arrays(self, plans: tuple[tuple[int, ...], ...], last: int | None,
                      end: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """:meth:`_plan_arrays` of every plan, one after the other, and where each begins."""
        arrays = [self._plan_arrays(plan, last, end) for plan in plans]
        offsets = np.zeros(len(arrays) + 1, dtype=np.int64)
        offsets[1:] = np.cumsum([len(chances) for _, chances in arrays])
        return (np.concatenate([frames for frames, _ in arrays]).reshape(-1, end),
                np.concatenate([chances for _, chances in arrays]), offsets)

    def _compiled_score(self, situation: _CompiledSituation, plan: tuple[int, ...]) -> float:
        """:meth:`PaddleResponse.hit_probability` through the compiled kernel."""
        response = self.response
        end = min(situation.last_target + 1, response.frameskip * len(plan))
        frames, chances = self._plan_arrays(tuple(plan), situation.history.last, end)
        return _kernel()(situation.weights, situation.drawn, situation.setpoints,
                         situation.history.seen, frames, chances, situation.targets,
                         situation.reach, situation.low, situation.high, response.step_px,
                         response.follow, response.min_probability)

    @functools.lru_cache(maxsize=16384)  # noqa: B019 (the model is frozen and hashable)
    def _plan_arrays(self, plan: tuple[int, ...], last: int | None,
                     end: int) -> tuple[np.ndarray, np.ndarray]:
        """The sticky outcomes of a plan (``PaddleResponse._plan_inputs``) as arrays: per-frame
        inputs (one row each, the first ``end`` frames) and their probabilities."""
        frames, chances = self._plan_full_arrays(plan, last)
        return np.ascontiguousarray(frames[:, :end]), chances

    @functools.lru_cache(maxsize=1024)  # noqa: B019 (the model is frozen and hashable)
    def _plan_full_arrays(self, plan: tuple[int, ...],
                          last: int | None) -> tuple[np.ndarray, np.ndarray]:
        """:meth:`_plan_arrays` over the plan's every frame."""
        combos = self.response._plan_outcomes(plan, last)
        frames = np.array([inputs for inputs, _ in combos], dtype=np.float64).reshape(
            len(combos), self.response.frameskip * len(plan))
        return frames, np.array([q for _, q in combos], dtype=np.float64)

    def ball_frames(self, ball: Ball, geometry: ContactGeometry,
                    steps: int) -> list[tuple[bool, float]]:
        """For each frame of the next ``steps`` steps: is the ball in the rows where the paddle
        meets it, and its centre x (straight, off the side walls)."""
        x, y, vx, vy = ball
        fs = self.response.frameskip
        fx, fy = vx / fs, vy / fs
        x_min, x_max = geometry.wall_left, geometry.wall_right
        top, bottom = geometry.contact_top, geometry.contact_bottom
        out = []
        for _ in range(fs * steps):
            x, y = x + fx, y + fy
            if x < x_min:
                x, fx = 2 * x_min - x, -fx
            elif x > x_max:
                x, fx = 2 * x_max - x, -fx
            out.append((top <= y <= bottom, x))
        return out


@functools.cache
def _kernel() -> Callable[..., float]:
    return compiled_kernel()


@functools.cache
def _batch_kernel() -> Callable[..., np.ndarray]:
    return optional.compiled("pct_perception._paddle_kernel", "hit_probabilities", INSTALL)


class _CompiledSituation:
    """A situation as the compiled kernel takes it: the history's states and the targets as
    float64 arrays (NaN: no target in that frame)."""

    __slots__ = ("history", "targets", "reach", "low", "high", "weights", "drawn", "setpoints",
                 "last_target")

    def __init__(self, history: History, targets: list[float | None], reach: float,
                 low: float, high: float) -> None:
        self.history, self.reach, self.low, self.high = history, reach, low, high
        states = history.states
        self.weights = np.array([w for w, _, _ in states], dtype=np.float64)
        self.drawn = np.array([d for _, d, _ in states], dtype=np.float64)
        self.setpoints = np.array([s for _, _, s in states], dtype=np.float64)
        self.targets = np.array([math.nan if t is None else t for t in targets],
                                dtype=np.float64)
        self.last_target = max(k for k, t in enumerate(targets) if t is not None)
