"""The perception of Gulrez & Mansell's PCT agent (arXiv:2108.01895), re-expressed for pctagent.

What the paper's agent perceives, and how (every number is a parameter)
-----------------------------------------------------------------------
* **Objects** - the frame is cropped to the playing area without the bricks
  (Breakout) or the opponent (Pong), converted to grayscale, binarised with
  Otsu's threshold and its outer contours are found
  (:func:`pct_perception.image.binarise`, :func:`pct_perception.objects.find_objects`).
  One object means only the paddle is visible: the ball is elsewhere (among
  the bricks, near the opponent) or not in play, and the agent presses FIRE
  (signal ``one_object``). Two objects are the paddle (the larger box) and the
  ball. With none, or more than two, nothing is updated: the paper's loop
  then repeats its last action, ours keeps every signal of the last frame.
* **Positions** - the paper's convention: along the paddle's axis the centre
  of the bounding box, ``x + w/2`` (Breakout) or ``y + h/2`` (Pong, transposed);
  across it the box's first row (Breakout: the top ``y``) or column (Pong: the
  left ``x``).
* **Landing point** - the straight line through the ball's last two positions,
  intersected with the paddle's line (``contact_line``), without wall
  reflections; when the ball did not move along the axis the line is parallel
  to the paddle's motion and the answer is the ball's own position.
* **Phase** - the ball approaches the paddle (Breakout: descends) when its
  across-axis coordinate grew since the last detection, recedes (ascends) when
  it shrank; when it did not change, the phase and the landing point of the
  last such frame are kept and ``ball_moved`` is 0 (the paper's loop does
  nothing then: the hierarchy holds its move direction).

The perceiver stops there: the paper's control (the target by phase, the
dead bands, the move direction MD with its wall rule) is units of the
hierarchy (``hierarchies/breakout-paper.yaml``: ``target``, ``band``,
``toward``, ``wall``, ``left_only``, ``move``, ``md``; see docs/paper.md).

Coordinates are those of the full frame (the paper worked in its crop; its
paddle row y = 94 is ``contact_line = 188``). The perceiver never reads RAM.
"""

from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, model_validator

from pct_core.api import (
    MAGENTA,
    Annotation,
    BoxMark,
    EnvInfo,
    PointMark,
    refuse_moved_params,
)
from pct_perception.image import Region, binarise, crop
from pct_perception.objects import Box, find_objects

Axis = Literal["x", "y"]


MOVED_TO_HIERARCHY = ("centre", "approach_dead_band", "receding_dead_band", "positive_stop")
"""Parameters of the 0.1 perceiver that were the paper's control (now units of the hierarchy)."""
WHERE_THEY_WENT = ("the paper's target, dead bands and move direction are units of the hierarchy "
                   "now (see hierarchies/breakout-paper.yaml and docs/paper.md)")
RETIRED_SIGNALS = {name: WHERE_THEY_WENT for name in ("target_x", "target_dx", "target_y",
                                                       "target_dy", "dead_band", "move_direction")}
"""0.1 signals that carried the paper's control; a spec reading them is told where it went."""


class PaperParams(BaseModel):
    """Parameters common to both games (defaults: Breakout's, the paper's own numbers)."""

    model_config = ConfigDict(extra="forbid", frozen=True, strict=True, allow_inf_nan=False)

    crop: tuple[int, int, int, int] = Field(
        (94, 194, 9, 150), strict=False, description="[top, bottom, left, right] of the "
        "searched area, half-open, full-frame px (the paper: rows 94-193, columns 9-149)")
    contact_line: float = Field(188.0, description="row (Breakout) or column (Pong) of the "
                                "paddle's line, in the ball-position convention, at which the "
                                "landing point is taken (the paper: row 94 of its crop)")
    degenerate_landing: float | None = Field(
        None, description="landing point reported when the ball did not move along the paddle's "
        "axis between its two positions (a path square to the paddle's line). null: the true "
        "intersection, the ball's own position. The paper's code reports x = 5 of its crop "
        "(14 here) from a division-by-zero fallback")
    landing_limit: float = Field(1000.0, gt=0, description="landing points farther than this "
                                 "(px, absolute) are clipped: a nearly flat path; the direction "
                                 "of the press does not change")

    @model_validator(mode="before")
    @classmethod
    def _refuse_moved(cls, value: object) -> object:
        return refuse_moved_params(value, MOVED_TO_HIERARCHY, WHERE_THEY_WENT)

    @model_validator(mode="after")
    def _consistent(self) -> PaperParams:
        top, bottom, left, right = self.crop
        Region(top, bottom, left, right)  # raises on an empty or negative region
        if bottom > 210 or right > 160:
            raise ValueError("crop must lie inside the 210x160 frame")
        return self


class BreakoutPaperParams(PaperParams):
    """Breakout: the paddle moves along x; the paper's crop, row and constants."""


class PongPaperParams(PaperParams):
    """Pong, transposed: the paddle moves along y; the crop leaves out the opponent."""

    crop: tuple[int, int, int, int] = Field(
        (34, 194, 20, 144), strict=False, description="[top, bottom, left, right] of the "
        "searched area, half-open: the field's rows, from right of the opponent's paddle to "
        "our paddle")
    contact_line: float = Field(139.0, description="column of the ball's left edge where the "
                                "landing point is taken: one column before our paddle's face")


def _signals(axis: Axis) -> dict[str, str]:
    a = axis  # the paddle's axis
    c = "y" if axis == "x" else "x"
    size = "width" if axis == "x" else "height"
    line = "landing_x" if axis == "x" else "crossing_y"
    phase = "ball_descending" if axis == "x" else "ball_approaching"
    return {
        f"paddle_{a}": f"paddle centre {a}, box {a} + {size}/2 (px, full frame)",
        f"paddle_{c}": f"paddle box's first {'row' if c == 'y' else 'column'} (px)",
        f"paddle_{size}": f"paddle box {size} (px)",
        "ball_x": "ball x (px): " + ("box centre x + w/2" if axis == "x" else "box left column")
                  + "; last known when not seen",
        "ball_y": "ball y (px): " + ("box top row" if axis == "x" else "box centre y + h/2")
                  + "; last known when not seen",
        "ball_present": "1 if paddle and ball were seen in this frame (two objects), else 0",
        "objects": "number of objects (outer contours) found in the crop",
        "one_object": "1 if only one object (the paddle) is seen: press FIRE, else 0",
        line: f"where the straight line through the ball's last two positions meets the "
              f"paddle's line ({a}, px, no wall reflections)",
        phase: "1 while the ball moves towards the paddle, 0 while it moves away (kept from "
               "the last frame the ball moved across the paddle's axis)",
        "ball_moved": "1 in a frame where the ball was seen and moved across the paddle's axis "
                      "since its last detection (phase and landing point were updated), else 0",
    }


BREAKOUT_SIGNALS = _signals("x")
PONG_SIGNALS = _signals("y")


def line_landing(a0: float, c0: float, a1: float, c1: float, line: float) -> float:
    """Where the straight line through ``(a0, c0)`` and ``(a1, c1)`` reaches ``c = line``.

    ``a`` is the coordinate along the paddle's axis, ``c`` across it. The
    caller guarantees ``c1 != c0`` (the ball moved across the axis).
    """
    if a1 == a0:
        return a1
    return a1 + (line - c1) * (a1 - a0) / (c1 - c0)


class PaperPerceiver:
    """The paper's perception for a paddle moving along ``axis`` (``"x"`` Breakout, ``"y"`` Pong)."""

    def __init__(self, params: PaperParams, env: EnvInfo | None, axis: Axis) -> None:
        self.params = p = params
        self.axis = axis
        top, bottom, left, right = p.crop
        self.region = Region(top, bottom, left, right)
        if env is not None:
            self.region.check_fits(tuple(env.obs_shape[:2]))
        self._offset = (left, top)
        a, c = ("x", "y") if axis == "x" else ("y", "x")
        size = "width" if axis == "x" else "height"
        self._names = (f"paddle_{a}", f"paddle_{c}", f"paddle_{size}",
                       "landing_x" if axis == "x" else "crossing_y",
                       "ball_descending" if axis == "x" else "ball_approaching")
        self.reset(None)

    # The paper's positions: the box's centre along the axis, its first row/column across it.
    def _along(self, b: Box) -> float:
        return b.x + b.w / 2.0 if self.axis == "x" else b.y + b.h / 2.0

    def _across(self, b: Box) -> float:
        return float(b.y if self.axis == "x" else b.x)

    def _size(self, b: Box) -> float:
        return float(b.w if self.axis == "x" else b.h)

    def reset(self, frame: np.ndarray | None) -> None:
        """Forget the last positions (the first frame is not needed)."""
        self.paddle: Box | None = None
        self.ball: Box | None = None
        self.paddle_along = (self.region.left + self.region.right) / 2.0 if self.axis == "x" \
            else (self.region.top + self.region.bottom) / 2.0
        self.paddle_across = float(self.region.bottom if self.axis == "x" else self.region.right)
        self.paddle_size = 0.0
        self.ball_along = self.paddle_along
        self.ball_across = self.paddle_across
        self.seen_before = False  # a ball position to draw the line from
        self.landing = self.paddle_along
        self.approaching = 0.0
        self.moved = 0.0
        self.objects = 0
        self.present = 0.0
        self.one = 0.0

    def perceive(self, frame: np.ndarray) -> dict[str, float]:
        boxes = find_objects(binarise(crop(frame, self.region), None), None, self._offset)
        n = self.objects = len(boxes)
        self.present = self.moved = 0.0
        if n == 1 or n == 2:
            if n == 2:
                paddle, ball = sorted(boxes, key=lambda b: (b.w * b.h, b.w), reverse=True)
            else:
                paddle, ball = boxes[0], None
            self.paddle = paddle
            self.paddle_along = self._along(paddle)
            self.paddle_across = self._across(paddle)
            self.paddle_size = self._size(paddle)
            self.one = 1.0 if n == 1 else 0.0
            if ball is not None:
                self.ball = ball
                self.present = 1.0
                self._follow(self._along(ball), self._across(ball))
        return self._emit()

    def _follow(self, a1: float, c1: float) -> None:
        """Phase and landing point from the ball's new position ``(a1, c1)``."""
        p = self.params
        a0, c0 = self.ball_along, self.ball_across
        known = self.seen_before
        self.ball_along, self.ball_across, self.seen_before = a1, c1, True
        if not known or c1 == c0:
            return  # no direction of motion: keep the last phase and landing point
        self.moved = 1.0
        if c1 > c0:  # towards the paddle
            lim = p.landing_limit
            if a1 == a0 and p.degenerate_landing is not None:
                landing = p.degenerate_landing
            else:
                landing = line_landing(a0, c0, a1, c1, p.contact_line)
            self.landing = -lim if landing < -lim else lim if landing > lim else landing
            self.approaching = 1.0
        else:
            self.approaching = 0.0

    def _emit(self) -> dict[str, float]:
        pa, pc, ps, line, phase = self._names
        if self.axis == "x":
            ball_x, ball_y = self.ball_along, self.ball_across
        else:
            ball_x, ball_y = self.ball_across, self.ball_along
        return {
            pa: self.paddle_along,
            pc: self.paddle_across,
            ps: self.paddle_size,
            "ball_x": ball_x,
            "ball_y": ball_y,
            "ball_present": self.present,
            "objects": float(self.objects),
            "one_object": self.one,
            line: self.landing,
            phase: self.approaching,
            "ball_moved": self.moved,
        }

    def annotations(self) -> list[Annotation]:
        """The boxes found in the last frame and the last landing point (for ``pct record``)."""
        shapes: list[Annotation] = []
        if self.paddle is not None:
            b = self.paddle
            shapes.append(BoxMark(b.x, b.y, b.w, b.h, "paddle"))
        if self.present and self.ball is not None:
            b = self.ball
            shapes.append(BoxMark(b.x, b.y, b.w, b.h, "ball"))
        line = self.params.contact_line
        label = "landing" if self.axis == "x" else "crossing"
        point = (self.landing, line) if self.axis == "x" else (line, self.landing)
        shapes.append(PointMark(*point, label, MAGENTA))
        return shapes


def make_breakout_perceiver(params: BreakoutPaperParams | None, env: EnvInfo) -> PaperPerceiver:
    return PaperPerceiver(params or BreakoutPaperParams(), env, "x")


def make_pong_perceiver(params: PongPaperParams | None, env: EnvInfo) -> PaperPerceiver:
    return PaperPerceiver(params or PongPaperParams(), env, "y")
