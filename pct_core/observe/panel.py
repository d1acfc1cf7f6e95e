"""The signal panel drawn beside each video frame: every unit's reference, perception, error.

Top: the agent's name, step, frame, score, lives and the action pressed, with
a bar of the press rate. Below, one block per unit in step order (top level
first): ``L<level> <name>`` and its gain, the current reference ``r``,
perception ``p``, error ``e`` and output ``out``, and a strip chart of ``r``
(orange) and ``p`` (cyan) over the last ``history`` steps, scaled to the
window's range (the dashed grey line is 0 when it is in range).
"""

from __future__ import annotations

from collections.abc import Sequence

import cv2
import numpy as np

from pct_core.api import CYAN, GREEN, ORANGE, RED, WHITE, Colour
from pct_core.observe.overlay import dashed_line, text_width
from pct_core.observe.overlay import put_text as _put_text
from pct_core.play.agent import Agent

GREY: Colour = (150, 150, 150)
DARK: Colour = (60, 60, 60)
BACKGROUND: Colour = (18, 18, 24)
REFERENCE_COLOUR = ORANGE
PERCEPTION_COLOUR = CYAN
HEADER_HEIGHT = 74
LINE = 16


def put_text(image: np.ndarray, text: str, x: int, y: int, colour: Colour,
             scale: float = 0.42, shadow: bool = False) -> int:
    """Panel text: on the plain background it needs no shadow."""
    return _put_text(image, text, x, y, colour, scale, shadow)


def _fmt(value: float) -> str:
    if not np.isfinite(value):
        return "nan"
    magnitude = abs(value)
    if magnitude >= 1000:
        return f"{value:+.0f}"
    if magnitude >= 100:
        return f"{value:+.1f}"
    return f"{value:+.2f}"


class SignalPanel:
    """Keeps each unit's recent reference and perception and draws the panel."""

    def __init__(self, agent: Agent, action_meanings: Sequence[str], width: int, height: int,
                 history: int = 120, title: str = "") -> None:
        hierarchy = agent.hierarchy
        self.units = [hierarchy.units[name] for name in hierarchy.order]
        self.levels = [hierarchy.levels[name] for name in hierarchy.order]
        self.actuator = hierarchy.actuator
        self.meanings = list(action_meanings)
        self.width, self.height = width, height
        self.history = history
        self.title = title
        self._values = np.zeros((len(self.units), 2, history))
        self._count = 0
        self._last_reward_step = -10**9
        self._last_reward = 0.0
        self._last_life_step = -10**9
        self._lives: int | None = None
        self._background: np.ndarray | None = None
        self._max_lives = 0

    def update(self, step: int, reward: float, lives: int) -> None:
        """Record this step's unit values (call once per step, before :meth:`draw`)."""
        i = self._count % self.history
        for k, unit in enumerate(self.units):
            self._values[k, 0, i] = unit.reference
            self._values[k, 1, i] = unit.perception
        self._count += 1
        if reward:
            self._last_reward_step, self._last_reward = step, reward
        if self._lives is not None and lives < self._lives:
            self._last_life_step = step
        self._lives = lives
        self._max_lives = max(self._max_lives, lives)

    def life_lost_recently(self, step: int, within: int = 20) -> bool:
        return step - self._last_life_step < within

    def _window(self, k: int) -> np.ndarray:
        n = min(self._count, self.history)
        start = self._count - n
        idx = np.arange(start, start + n) % self.history
        return self._values[k][:, idx]

    def draw(self, image: np.ndarray, step: int, frame_number: int, score: float, lives: int,
             action: int) -> None:
        """Draw the whole panel on ``image`` (``height x width x 3`` RGB, modified in place)."""
        if self._background is None or self._background.shape != image.shape:
            self._background = np.empty(image.shape, np.uint8)
            self._background[:] = BACKGROUND
        np.copyto(image, self._background)
        w = self.width
        y = 18
        put_text(image, self.title, 8, y, WHITE, 0.5)
        put_text(image, f"step {step}  frame {frame_number}", 8, y + LINE + 2, GREY)
        x = 8
        x += put_text(image, f"score {score:g}", x, y + 2 * LINE + 4, WHITE) + 6
        if step - self._last_reward_step < 30:
            colour = GREEN if self._last_reward > 0 else RED
            x += put_text(image, f"({self._last_reward:+g})", x, y + 2 * LINE + 4, colour) + 6
        if self._max_lives > 0:  # games without lives (Pong) report 0 throughout
            put_text(image, f"lives {lives}", x + 6, y + 2 * LINE + 4,
                     RED if self.life_lost_recently(step) else WHITE)
        meaning = self.meanings[action] if 0 <= action < len(self.meanings) else str(action)
        pressed = self.actuator.pressed
        put_text(image, f"action {meaning}", 8, y + 3 * LINE + 6,
                 GREEN if pressed > 0 else ORANGE if pressed < 0 else WHITE)
        # press-rate bar, -1 .. +1
        bx0, bx1, by = w - 150, w - 12, y + 3 * LINE + 1
        put_text(image, "press", bx0 - text_width("press") - 6, by + 5, GREY)
        cv2.rectangle(image, (bx0, by - 5), (bx1, by + 5), DARK, 1)
        mid = (bx0 + bx1) // 2
        end = int(round(mid + (bx1 - bx0) / 2 * max(-1.0, min(1.0, self.actuator.press_rate))))
        cv2.rectangle(image, (min(mid, end), by - 3), (max(mid, end), by + 3), GREEN, -1)
        cv2.line(image, (mid, by - 6), (mid, by + 6), GREY, 1)

        n = len(self.units)
        if n == 0:
            return
        block = (self.height - HEADER_HEIGHT) / n
        for k, (unit, level) in enumerate(zip(self.units, self.levels)):
            top = int(HEADER_HEIGHT + k * block)
            bottom = int(HEADER_HEIGHT + (k + 1) * block) - 6
            self._draw_unit(image, k, unit, level, top, bottom)

    def _draw_unit(self, image: np.ndarray, k: int, unit, level: int, top: int,
                   bottom: int) -> None:
        w = self.width
        cv2.line(image, (4, top), (w - 4, top), DARK, 1)
        y = top + 15
        put_text(image, f"L{level} {unit.name}", 8, y, WHITE, 0.46)
        gain = f"gain {unit.gain:g}"
        put_text(image, gain, w - 10 - text_width(gain), y, GREY)
        y += LINE
        x = 8
        for text, colour in ((f"r {_fmt(unit.reference)}", REFERENCE_COLOUR),
                             (f"p {_fmt(unit.perception)}", PERCEPTION_COLOUR),
                             (f"e {_fmt(unit.error)}", WHITE),
                             (f"out {_fmt(unit.output)}", GREY)):
            x += put_text(image, text, x, y, colour) + 12
        c_top, c_bottom = y + 6, bottom
        if c_bottom - c_top < 12:
            return
        c_left, c_right = 8, w - 10
        cv2.rectangle(image, (c_left, c_top), (c_right, c_bottom), DARK, 1)
        values = self._window(k)
        if values.shape[1] == 0:
            return
        finite = values[np.isfinite(values)]
        if finite.size == 0:
            return
        lo, hi = float(finite.min()), float(finite.max())
        if hi - lo < 1e-9:
            lo, hi = lo - 1.0, hi + 1.0
        pad = (hi - lo) * 0.08
        lo, hi = lo - pad, hi + pad
        span_y = c_bottom - c_top - 2

        def to_y(v: np.ndarray) -> np.ndarray:
            return c_bottom - 1 - (v - lo) / (hi - lo) * span_y

        if lo < 0 < hi:
            zy = int(round(float(to_y(np.array(0.0)))))
            dashed_line(image, (c_left + 1, zy), (c_right - 1, zy), DARK, 1, 4)
        n = values.shape[1]
        xs = c_right - 1 - (n - 1 - np.arange(n)) * (c_right - c_left - 2) / max(1, self.history - 1)
        for row, colour in ((0, REFERENCE_COLOUR), (1, PERCEPTION_COLOUR)):
            ys = to_y(np.nan_to_num(values[row], nan=lo))
            pts = np.stack([xs, ys], axis=1).round().astype(np.int32)
            cv2.polylines(image, [pts], False, colour, 1, cv2.LINE_AA)
            cv2.circle(image, (int(pts[-1, 0]), int(pts[-1, 1])), 2, colour, -1)
        put_text(image, _fmt(hi - pad).lstrip("+"), c_left + 3, c_top + 12, GREY, 0.35)
        put_text(image, _fmt(lo + pad).lstrip("+"), c_left + 3, c_bottom - 4, GREY, 0.35)
