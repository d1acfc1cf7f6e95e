"""The chance that the paddle meets the ball, for each press this step (``catch_chances``).

At frameskip 4 one press moves Breakout's paddle 22-25 px against a catch window of +-6 or
+-8 px, and where the paddle is at the frames of contact depends on the presses of the last
two steps and on the sticky frames that delayed them (docs/results.md, "Breakout in
detail"). While the descending ball will reach the paddle's rows within ``catch_steps``
steps, :class:`CatchChances` reports, for resting, RIGHT and LEFT this step (each followed by
the best presses after it), the chance that some frame of contact finds the ball over the
paddle. It is a perception of consequences: the game's paddle response
(:class:`pct_perception.paddle_response.PaddleResponse`, from the presses the agent reports
having made and the paddle positions seen) and the ball's own path; which press to make is
for the hierarchy to choose.

What was measured (throw-away scripts, RAM as the oracle only): the ball is met in every
frame in which its centre is at or below ``landing_y`` and at most ``contact_depth`` rows
lower and the ball's 2 columns overlap the paddle's (ball centre within +-w/2 of the paddle
centre); the drawn paddle's centre stays within ``field_left + (w-1)/2`` and
``paddle_left_max + (w-1)/2``.
"""

from __future__ import annotations

import itertools
from collections import deque
from collections.abc import Sequence

from pct_perception.paddle_response import PaddleResponse

CATCH_SIGNALS: dict[str, str] = {
    "contact_near": "1 while the descending ball reaches the paddle's rows within catch_steps "
                    "steps (the catch chances are computed), else 0 (needs catch_chances: true)",
    "catch_rest": "chance (0..1) that the paddle meets the ball if this step rests (NOOP) and "
                  "the next steps press as well as they can; 0 unless contact_near "
                  "(needs catch_chances: true)",
    "catch_right": "the same, if this step presses RIGHT (needs catch_chances: true)",
    "catch_left": "the same, if this step presses LEFT (needs catch_chances: true)",
}
"""The signals ``catch_chances: true`` adds."""

HISTORY_STEPS = 8
"""Presses (and positions) remembered: enough for the paddle's lag to be forgotten."""


def press_of(meaning: str) -> int:
    """+1 for an action that holds RIGHT, -1 for LEFT, 0 for any other."""
    if "RIGHT" in meaning:
        return 1
    if "LEFT" in meaning:
        return -1
    return 0


class CatchChances:
    """The paddle's recent presses and positions, and the catch chance of each press now."""

    def __init__(self, response: PaddleResponse, action_meanings: Sequence[str], *,
                 landing_y: float, contact_depth: float, steps: int, x_min: float,
                 x_max: float, left_min: int, left_max: int) -> None:
        self.response = response
        self.presses_of = [press_of(m) for m in action_meanings]
        self.landing_y, self.depth, self.steps = landing_y, contact_depth, steps
        self.x_min, self.x_max = x_min, x_max
        self.left_min, self.left_max = left_min, left_max
        self.done: deque[int] = deque(maxlen=HISTORY_STEPS)
        self.seen: deque[float] = deque(maxlen=HISTORY_STEPS + 1)
        self.noted = 0
        self.follow = list(itertools.product((0, 1, -1), repeat=steps - 1))
        """The presses after this step's, each sequence tried for the best."""

    def reset(self) -> None:
        """Forget the presses and positions (a new episode)."""
        self.done.clear()
        self.seen.clear()
        self.noted = 0

    def note_action(self, action: int) -> None:
        """The action the agent chose on the last frame (its press is what the paddle got)."""
        presses = self.presses_of
        self.noted = presses[action] if 0 <= action < len(presses) else 0

    def update(self, paddle_x: float, paddle_width: int, ball: tuple[float, float, float, float]
               | None) -> list[float]:
        """``[contact_near, catch_rest, catch_right, catch_left]`` for this frame.

        ``ball``: the ball's centre and velocity per step, or None when it is not in play.
        """
        if self.seen:  # the step since the last frame: its press (rest if none was noted)
            self.done.append(self.noted)
        self.noted = 0
        self.seen.append(paddle_x)
        values = [0.0, 0.0, 0.0, 0.0]
        if ball is None or ball[3] <= 0:
            return values
        frames = self._ball_frames(*ball)
        if not any(meet for meet, _ in frames):
            return values
        half = paddle_width / 2.0
        low = self.left_min + (paddle_width - 1) / 2.0
        high = self.left_max + (paddle_width - 1) / 2.0
        response = self.response
        history = response.states(list(self.done), list(self.seen))
        targets = [bx if meet else None for meet, bx in frames]
        values[0] = 1.0
        for index, press in enumerate((0, 1, -1)):
            best = max(response.hit_probability(history, (press, *rest), targets, half, low, high)
                       for rest in self.follow)
            values[index + 1] = min(1.0, best)
        return values

    def _ball_frames(self, x: float, y: float, vx: float, vy: float) -> list[tuple[bool, float]]:
        """For each frame of the next ``steps`` steps: is the ball in the rows where the paddle
        meets it, and its centre x (straight, off the side walls)."""
        fs = self.response.frameskip
        fx, fy = vx / fs, vy / fs
        x_min, x_max = self.x_min, self.x_max
        top, bottom = self.landing_y, self.landing_y + self.depth
        out = []
        for _ in range(fs * self.steps):
            x, y = x + fx, y + fy
            if x < x_min:
                x, fx = 2 * x_min - x, -fx
            elif x > x_max:
                x, fx = 2 * x_max - x, -fx
            out.append((top <= y <= bottom, x))
        return out
