"""Breakout perception from raw pixels: paddle, ball, bricks and landing point.

How it works (every number below is a parameter of :class:`BreakoutParams`)
------------------------------------------------------------------------------
The background is black, so "lit" means "any channel non-zero", and an RGB
frame is read as a 2-D byte plane three times wider (zero-copy, see
:func:`pct_perception.image.byte_plane`): RGB and grayscale observations go
through the same code. The workhorse is ``cv2.boundingRect`` of a region
(~1 us), which is the ball's box whenever the region holds only the ball.

* **Paddle** - the bounding box of one paddle row. The right side wall at the
  paddle's height has the paddle's colour, so the row is cut at the field's
  edge and a paddle touching it is clipped: its left edge (always visible) and
  the current width give the centre. The width is re-learnt whenever an
  unclipped run has one of ``paddle_widths`` (16 -> 12 after the ball reaches
  the top wall, 16 again on a new life). A run of another length (the ball
  touching the paddle's row) is split into runs and resolved by continuity.
* **Bricks** - a background model. Bricks are whole ``brick_width x
  brick_height`` cells, so a cell at least half lit is a brick and a ball
  crossing an empty cell lights at most a fraction of it. The model ``bg`` is
  the frame with the empty cells blacked out; it is rebuilt only when the
  number of lit bytes in the brick band shows that bricks vanished (fewer than
  in ``bg``) or appeared (more than ``bg`` plus a ball); about 200 times an
  episode.
* **Ball** - the ball takes the colour of the brick row it is in, so among
  the bricks it is found in ``|frame - bg|`` (where it overlaps a brick it is
  invisible, and the visible part gives its position). Above and below the
  bricks the background is black and the frame itself is searched. Each step
  first searches a window around the tracker's prediction (margin: twice the
  speed, which covers an unpredicted bounce, plus ``search_margin``); only
  when that fails is the whole field searched (and, last, the rows under the
  paddle). A box too large to be the ball means stale bricks: rebuild and
  search again, then fall back to contours filtered by size.
* **Landing point** - where the ball's centre will reach ``landing_y`` (the
  ball's centre when its bottom touches the paddle's top row), with
  reflections off the side walls. Descending below the bricks this is closed
  form (:func:`pct_perception.trajectory.crossing_horizontal`). Ascending
  (``ascending="bricks"``, the default) the ball is followed through the brick
  grid: it bounces (vertical velocity flips, horizontal kept) off the first
  intact brick on its path or off the top wall, and is followed down again,
  through holes and over the wall, up to ``max_bounces`` bounces; then the
  prediction gives up and reports the ball's x. ``"top_wall"`` ignores the
  bricks and bounces off the top wall only; ``"ball_x"`` reports the ball's x
  while it rises. Unknown speed changes (the ball speeds up after some hits)
  and paddle bounces are not modelled.
* **What each side would achieve** - Breakout's paddle assigns the ball's
  outgoing direction from where the ball meets it: left of the paddle's centre
  it leaves to the left, right of it to the right, at the incoming speed. When
  the descending ball passes below the bricks (``final_descent`` rises: from
  here its path to the paddle is straight), the outgoing path of each side is
  followed from the landing point through the brick grid, and the bricks it
  surely hits (:func:`pct_breakout.landing.path_hits`, from every start within
  ``+-aim_spread`` px) are reported as ``left_path_bricks`` and
  ``right_path_bricks``, held for the rest of the descent.

The perceiver reports what *is* and what *would be*; it chooses nothing.
Where on the paddle to meet the ball (the contact offset, the loop breaker
that aims when no brick has fallen for a while, the deliberate drop) is
chosen by units of the hierarchy (``hierarchies/breakout.yaml``: ``loop``,
``side``, ``aim``, ``contact``, ...), summed with ``landing_x`` into the
tree's reference.

Conventions
-----------
Positions are full-frame pixels, centres in the pixel-centre convention (a
2-px ball at columns 10-11 has x 10.5; the paddle's centre is its left edge +
(width - 1) / 2). The ball's y follows the game's own coordinate (RAM y + 9,
the row of its top edge when drawn below the bricks): above row
``ball_drawn_high_above`` the game draws the ball a row higher, and the
perceiver corrects for it so that y and vy do not jump there. Velocities and
``steps_to_landing`` are per environment step (``frameskip`` frames).
Missing things keep their last values: while the ball is briefly unseen
(``ball_present`` 0, e.g. inside a brick of its colour) its position is
extrapolated; ``ball_absent`` becomes 1 only when it has been unseen for more
than ``lost_after_frames`` frames, or at once when it was last placed past the
paddle (``missed_y``).

The perceiver never reads RAM; the tests use RAM as an independent oracle.
"""

from __future__ import annotations

import math
from typing import Literal

import cv2
import numpy as np
from pydantic import BaseModel, ConfigDict, Field, model_validator

from pct_breakout.contact import CATCH_SIGNALS, STATE, CatchChances, paddle_model
from pct_breakout.landing import BrickField, march, path_hits
from pct_core.api import (
    CYAN,
    Annotation,
    BoxMark,
    EnvInfo,
    LineMark,
    PointMark,
    refuse_moved_params,
)
from pct_perception.grid import expand_cells, filled_cells
from pct_perception.image import byte_plane
from pct_perception.objects import SizeFilter, find_objects, nearest
from pct_perception.paddle_contact import ContactGeometry, PaddleBallState, PaddleHistory
from pct_perception.tracking import ObjectTracker
from pct_perception.trajectory import crossing_horizontal

SIGNALS: dict[str, str] = {
    "paddle_x": "paddle centre x (px, full-frame coordinates)",
    "paddle_vx": "paddle velocity (px per step, + is right)",
    "paddle_width": "paddle width (px): 16, or 12 after the ball reached the top wall",
    "ball_x": "ball centre x (px); extrapolated through short misses, last known when absent",
    "ball_y": "ball centre y (px, + is down)",
    "ball_vx": "ball velocity x (px per step)",
    "ball_vy": "ball velocity y (px per step, + is down)",
    "ball_present": "1 if the ball was seen in this frame, else 0",
    "ball_absent": "1 if no ball is in play (a launch, FIRE, is needed), else 0",
    "landing_x": "predicted ball centre x when it reaches the paddle's row (px), with wall and "
                 "brick bounces; the ball x when no prediction is possible",
    "steps_to_landing": "steps until the ball reaches the paddle's row; max_prediction_steps "
                        "when unknown, 0 once it is past",
    "ball_descending": "1 if the ball moves down, else 0",
    "ball_dx": "ball_x - paddle_x (px)",
    "landing_dx": "landing_x - paddle_x (px)",
    "bricks_remaining": "number of bricks on the wall",
    "steps_since_brick": "steps since a brick was last destroyed (or a new ball was served)",
    "final_descent": "1 from the step the descending ball is below the bricks (its path to "
                     "the paddle is straight) until it rises or is lost, else 0",
    "left_path_bricks": "bricks the ball's outgoing path surely hits if it meets the paddle left "
                        "of its centre (leaves to the left), predicted as final_descent rises",
    "right_path_bricks": "bricks the outgoing path surely hits if the ball meets the paddle "
                         "right of its centre, predicted as final_descent rises",
}

MOVED_TO_HIERARCHY = ("centre_offset", "aim_offset", "aim_after_frames", "aim_switch_frames",
                      "drop_after_frames", "drop_offset")
"""Parameters of the 0.1 perceiver that chose the contact offset (now units of the hierarchy)."""
WHERE_THEY_WENT = ("the contact offset and the loop breaker are units of the hierarchy now (see "
                   "the units loop, side, choice and aim in hierarchies/breakout.yaml)")
RETIRED_SIGNALS = {name: WHERE_THEY_WENT for name in ("target_x", "target_dx", "contact_offset")}
"""0.1 signals that carried the perceiver's choice; a spec reading them is told where it went."""

MINIMAL_ACTIONS = ("NOOP", "FIRE", "RIGHT", "LEFT")
"""Breakout's minimal action set: the meanings assumed for a perceiver built without an env."""


class BreakoutParams(BaseModel):
    """Parameters of the Breakout perceiver; the defaults are the game's geometry.

    Coordinates are pixels of the full 210x160 frame; ranges are half-open
    (``field_right`` is the first column of the right wall).
    """

    model_config = ConfigDict(extra="forbid", frozen=True, strict=True, allow_inf_nan=False)

    field_left: int = Field(8, ge=0, description="first column right of the left wall")
    field_right: int = Field(152, description="first column of the right wall")
    field_top: int = Field(32, ge=0, description="first row below the top wall")
    bricks_top: int = Field(57, description="first row of the top brick row")
    brick_rows: int = Field(6, ge=0)
    brick_height: int = Field(6, ge=1)
    brick_width: int = Field(8, ge=1)
    paddle_top: int = Field(189, description="first row of the paddle")
    paddle_row: int = Field(192, description="the row scanned for the paddle")
    below_paddle_bottom: int = Field(196, description="rows paddle_row+1 .. this-1 are searched "
                                     "for a ball that missed the paddle")
    paddle_widths: tuple[int, ...] = Field((16, 12), min_length=1, strict=False,
                                           description="possible paddle widths, the first at a new life")
    ball_width: int = Field(2, ge=1)
    ball_height: int = Field(4, ge=1)
    landing_y: float = Field(187.5, description="ball centre y when its bottom touches the paddle")
    missed_y: float = Field(193.5, description="an unseen ball last placed below this centre y "
                            "has passed the paddle: it is absent at once (above, it may be "
                            "hidden at the paddle as it bounces)")
    ball_x_min: float = Field(7.5, description="ball centre x where it bounces off the left wall "
                              "(the ball enters the wall by a pixel)")
    ball_x_max: float = Field(151.5, description="ball centre x where it bounces off the right wall")
    ball_y_min: float = Field(33.5, description="ball centre y where it bounces off the top wall")
    brick_contact_above: float = Field(-1.5, description="ball centre y, relative to a brick row's "
                                       "top row, at which the ball bounces off it from above")
    brick_contact_below: float = Field(1.5, description="ball centre y, relative to the row under "
                                       "a brick row, at which the ball bounces off it from below")
    ascending: Literal["bricks", "top_wall", "ball_x"] = "bricks"
    max_bounces: int = Field(12, ge=0, description="brick/wall bounces followed by the prediction")
    max_prediction_steps: float = Field(1000.0, gt=0)
    search_margin: int = Field(3, ge=0, description="extra px around the predicted ball box")
    max_jump_per_frame: float = Field(10.0, gt=0, description="ball moves farther than this per "
                                      "frame (beyond prediction) only when it respawns")
    lost_after_frames: int = Field(6, ge=0, description="frames unseen before the ball is lost")
    position_tolerance: float = Field(1.0, ge=0, description="px of error of one ball position "
                                      "(whole-pixel drawing); bounds the velocity estimate")
    ball_drawn_high_above: int = Field(93, description="a ball whose box starts above this row is "
                                       "drawn ball_drawn_shift rows higher than below it")
    ball_drawn_shift: int = Field(1, description="reported y is corrected by this, so that the "
                                  "ball's y and vy do not jump at ball_drawn_high_above")
    brick_check_every: int = Field(32, ge=1, description="frames between two brick counts "
                                   "(also counted whenever the ball is searched near the bricks)")
    aim_spread: float = Field(2.0, ge=0, description="a side's path counts a brick only if it "
                              "hits it from every start within +-this many px of the landing "
                              "point (prediction error)")
    ball_vx_step: float = Field(0.0, ge=0, description="px per frame: the game's horizontal "
                                "ball speeds are whole multiples of this (Breakout: 0.5); the "
                                "measured ball_vx is rounded to the nearest one (never to 0). "
                                "0: reported as measured")
    bounces_keep_speed: bool = Field(False, description="the ball tracker keeps the speed across "
                                     "bounces (the game does): a move shorter than expected "
                                     "is a bounce inside the step, a sample off the speed just "
                                     "after a side-wall bounce a wall that reflected a pixel "
                                     "early; otherwise the speed is re-estimated from the next "
                                     "samples")

    catch_chances: bool = Field(False, description="also report contact_near, catch_rest, "
                                "catch_right and catch_left: the chance that the paddle meets "
                                "the ball for each press this step (the 0.3 form of a "
                                "lookahead with model paddle_response and candidates rest 0, "
                                "right 1, left -1, horizon catch_steps; pct_breakout.contact)")
    paddle_step_px: float = Field(5.5, gt=0, description="px the paddle's set-point moves per "
                                  "frame of a held button (catch_chances; measured; a "
                                  "lookahead sets its model's step_px)")
    paddle_follow: float = Field(0.5, gt=0, le=1, description="share of its gap to the "
                                 "set-point the drawn paddle closes each frame (catch_chances)")
    sticky_probability: float | None = Field(None, ge=0, lt=1, description="the chance that "
                                             "a frame repeats the previous input "
                                             "(catch_chances); null: the environment's "
                                             "repeat_action_probability (ALE v5: 0.25)")
    paddle_left_max: int = Field(144, description="the paddle's left column stops here at the "
                                 "right wall (reported in the paddle_ball state; at the left "
                                 "wall: field_left)")
    contact_depth: float = Field(5.0, ge=0, description="rows below landing_y in which the "
                                 "ball's centre can still be met by the paddle (reported in "
                                 "the paddle_ball state)")
    catch_steps: int = Field(2, ge=1, le=3, description="steps ahead the catch chances look "
                             "(catch_chances): contact_near is 1 while the ball reaches the "
                             "paddle's rows within them")

    @model_validator(mode="before")
    @classmethod
    def _refuse_moved(cls, value: object) -> object:
        return refuse_moved_params(value, MOVED_TO_HIERARCHY, WHERE_THEY_WENT)

    @model_validator(mode="after")
    def _consistent(self) -> BreakoutParams:
        if not self.field_left < self.field_right <= 160:
            raise ValueError("need field_left < field_right <= 160")
        if (self.field_right - self.field_left) % self.brick_width:
            raise ValueError("the field width must be a whole number of bricks")
        bricks_bottom = self.bricks_top + self.brick_rows * self.brick_height
        if not self.field_top <= self.bricks_top <= bricks_bottom <= self.paddle_top:
            raise ValueError("need field_top <= bricks_top <= bricks bottom <= paddle_top")
        if not self.paddle_top <= self.paddle_row < self.below_paddle_bottom <= 210:
            raise ValueError("need paddle_top <= paddle_row < below_paddle_bottom <= 210")
        if not self.ball_x_min < self.ball_x_max or not self.ball_y_min < self.landing_y:
            raise ValueError("need ball_x_min < ball_x_max and ball_y_min < landing_y")
        return self


class BreakoutPerceiver:
    """Turns Breakout frames (RGB or grayscale) into the signals of :data:`SIGNALS`."""

    def __init__(self, params: BreakoutParams | None = None, env: EnvInfo | None = None) -> None:
        p = self.params = params or BreakoutParams()
        self.frameskip = max(1, env.frameskip if env is not None else 1)
        if env is not None and tuple(env.obs_shape[:2]) != (210, 160):
            raise ValueError(f"Breakout frames are 210x160, got {env.obs_shape}")
        fs = self.frameskip
        self.tracker = ObjectTracker(
            max_jump=p.max_jump_per_frame * fs + p.ball_height,
            lost_after=max(1, math.ceil(p.lost_after_frames / fs)),
            tolerance=p.position_tolerance,
            x_bounds=(p.ball_x_min, p.ball_x_max),
            keep_speed=p.bounces_keep_speed,
        )
        self._check_every = max(1, math.ceil(p.brick_check_every / fs))
        # Brick geometry.
        self._band_top = p.bricks_top
        self._band_bottom = p.bricks_top + p.brick_rows * p.brick_height
        self._cols = (p.field_right - p.field_left) // p.brick_width
        # Ball-centre y at which the ball touches brick row r from above / below.
        self._field = BrickField(
            x_min=p.ball_x_min, x_max=p.ball_x_max, y_min=p.ball_y_min, landing_y=p.landing_y,
            row_top_lines=tuple(p.bricks_top + r * p.brick_height + p.brick_contact_above
                                for r in range(p.brick_rows)),
            row_bottom_lines=tuple(p.bricks_top + (r + 1) * p.brick_height + p.brick_contact_below
                                   for r in range(p.brick_rows)),
            left=p.field_left, brick_width=p.brick_width, columns=self._cols)
        bottoms = self._field.row_bottom_lines
        self._below_bricks_y = bottoms[-1] if bottoms else p.ball_y_min
        self._ball_filter = SizeFilter(max_w=p.ball_width + 1, max_h=p.ball_height + 2)
        self._max_w, self._max_h = p.ball_width + 1, p.ball_height + 2
        self._area = (p.field_top, p.paddle_top, p.field_left, p.field_right)
        self._margin_x = p.search_margin + p.ball_width
        self._margin_y = p.search_margin + p.ball_height
        self._landing_y, self._max_steps = p.landing_y, p.max_prediction_steps
        self._vx_step = p.ball_vx_step * fs
        self._missed_y = p.missed_y
        self._bpp = 0
        self._bg = np.zeros((0, 0), dtype=np.uint8)  # the brick model, allocated by _setup
        self._bl = self._br = 0  # the field's byte columns
        self._box_rows = self._area[:2]
        self._frame_shape: tuple[int, ...] = ()
        self.history = PaddleHistory(env.action_meanings if env is not None
                                     else MINIMAL_ACTIONS)
        """The presses the agent reports (``note_action``) and the paddle positions seen."""
        self.note_action = self.history.note_action
        self.state = PaddleBallState(self.history, ContactGeometry(
            contact_top=p.landing_y, contact_bottom=p.landing_y + p.contact_depth,
            wall_left=p.ball_x_min, wall_right=p.ball_x_max, left_min=p.field_left,
            left_max=p.paddle_left_max))
        """What the ``paddle_response`` forward model reads (:meth:`model_state`)."""
        self.catch: CatchChances | None = None
        if p.catch_chances:
            self.catch = CatchChances(paddle_model(p.paddle_step_px, p.paddle_follow,
                                                   p.sticky_probability, env, fs), p.catch_steps)
        self.reset(None)

    # ------------------------------------------------------------------ state

    def reset(self, frame: np.ndarray | None) -> None:
        """Forget everything; learn the bricks and the paddle from ``frame`` if given."""
        p = self.params
        self.t = 0
        self.tracker.reset()
        self.paddle_left = (p.field_left + p.field_right - p.paddle_widths[0]) // 2
        self.paddle_width = p.paddle_widths[0]
        self.paddle_x = self.paddle_left + (self.paddle_width - 1) / 2.0
        self.paddle_vx = 0.0
        self.cells = np.zeros((p.brick_rows, self._cols), dtype=bool)
        self._cells_list = self.cells.tolist()
        self.brick_version = 0
        self._landing_key: tuple[int, int] | None = None
        self._landing_since = 0
        self._landing_t: float | None = None
        self.bricks_remaining = 0
        self._bg_count = -1  # no brick model yet
        self._t_check = 0
        self._t_brick = 0
        self._was_absent = True
        self._absent_since = -(10 ** 9)
        self._checked_this_step = False
        self.final_descent = False
        self.left_path_bricks = self.right_path_bricks = 0
        self._absent = True
        self.last_box: tuple[int, int, int, int] | None = None
        self.landing_x = (p.field_left + p.field_right) / 2.0
        self.steps_to_landing = p.max_prediction_steps
        self.history.reset()
        if frame is not None:
            plane = self._setup(frame)
            self._rebuild_bricks(plane)
            self._find_paddle(plane)
            self.paddle_vx = 0.0

    def _setup(self, frame: np.ndarray) -> np.ndarray:
        """The frame as a byte plane; (re)allocate buffers when the frame format changes."""
        if frame.shape == self._frame_shape:
            return frame if frame.ndim == 2 else frame.reshape(self._bg.shape)  # the hot path
        plane, bpp = byte_plane(frame)
        if plane.shape[0] < self.params.below_paddle_bottom or plane.shape[1] < 160 * bpp:
            raise ValueError(f"frame too small for Breakout: {frame.shape}")
        self._frame_shape = frame.shape
        self._bpp = bpp
        self._bg = np.zeros_like(plane)
        self._bg_count = -1  # force a rebuild
        p = self.params
        self._bl, self._br = p.field_left * bpp, p.field_right * bpp
        return plane

    # ------------------------------------------------------------------ bricks

    def _rebuild_bricks(self, plane: np.ndarray) -> None:
        """Re-learn which bricks exist and redraw the background model."""
        p = self.params
        top, bottom, bl, br = self._band_top, self._band_bottom, self._bl, self._br
        if bottom == top:
            self._bg_count = 0
            return
        band = plane[top:bottom, bl:br]
        cells = filled_cells(band, p.brick_height, p.brick_width * self._bpp)
        bg_band = self._bg[top:bottom, bl:br]
        np.copyto(bg_band, band)
        bg_band[~expand_cells(cells, p.brick_height, p.brick_width * self._bpp)] = 0
        self._bg_count = cv2.countNonZero(bg_band)
        remaining = int(cells.sum())
        if remaining < self.bricks_remaining:
            self._t_brick = self.t
        self.bricks_remaining = remaining
        if cells.shape != self.cells.shape or not np.array_equal(cells, self.cells):
            self.cells = cells
            self._cells_list = cells.tolist()
            self.brick_version += 1

    def _check_bricks(self, plane: np.ndarray) -> None:
        """Rebuild the brick model if the brick band's lit-byte count says it is stale."""
        if self._checked_this_step:
            return
        self._checked_this_step = True
        self._t_check = self.t
        count = cv2.countNonZero(plane[self._band_top:self._band_bottom, self._bl:self._br])
        p = self.params
        if count < self._bg_count or count > self._bg_count + p.ball_width * p.ball_height * self._bpp:
            self._rebuild_bricks(plane)

    # ------------------------------------------------------------------ paddle

    def _find_paddle(self, plane: np.ndarray) -> None:
        p, bpp = self.params, self._bpp
        row = plane[p.paddle_row:p.paddle_row + 1, self._bl:self._br]
        x, _, w, _ = cv2.boundingRect(row)
        if w == 0:
            self.paddle_vx = 0.0
            return  # not drawn: keep the last position
        left = x // bpp + p.field_left
        n = (x + w - 1) // bpp + p.field_left - left + 1
        clipped = left + n >= p.field_right
        if not (n == self.paddle_width or (clipped and n < self.paddle_width)):
            if not clipped and n in p.paddle_widths:
                self.paddle_width = n
            else:
                left = self._resolve_paddle(row)
        x_new = left + (self.paddle_width - 1) / 2.0
        self.paddle_vx = x_new - self.paddle_x
        self.paddle_x = x_new
        self.paddle_left = left

    def _resolve_paddle(self, row: np.ndarray) -> int:
        """Slow path: the paddle row also holds the ball (or the width changed).

        Split the lit pixels into runs; an unclipped run of a known paddle width
        is the paddle (and sets the width); otherwise the paddle is at one end
        of a run, whichever is nearer its last position. Returns the left edge.
        """
        p, bpp = self.params, self._bpp
        lit = row[0].reshape(-1, bpp).any(axis=1) if bpp > 1 else row[0] != 0
        xs = np.flatnonzero(lit) + p.field_left
        runs = [(int(r[0]), len(r)) for r in np.split(xs, np.flatnonzero(np.diff(xs) > 1) + 1)]
        prev = self.paddle_left
        exact = [(s, n) for s, n in runs if n in p.paddle_widths and s + n < p.field_right]
        if exact:
            start, n = min(exact, key=lambda run: abs(run[0] - prev))
            self.paddle_width = n
            return start
        candidates = [s for s, _ in runs]
        candidates += [s + n - self.paddle_width for s, n in runs if n > self.paddle_width]
        return min(candidates, key=lambda c: abs(c - prev))

    # ------------------------------------------------------------------ ball

    def _search(self, plane: np.ndarray, y0: int, y1: int, x0: int, x1: int,
                ) -> tuple[int, int, int, int] | None:
        """Box (x, y, w, h) of what differs from the brick model in a region, or ``None``."""
        bpp = self._bpp
        sub = plane[y0:y1, x0 * bpp:x1 * bpp]
        if y0 < self._band_bottom and y1 > self._band_top and self._bg_count:
            self._check_bricks(plane)
            sub = cv2.absdiff(sub, self._bg[y0:y1, x0 * bpp:x1 * bpp])
        x, y, w, h = cv2.boundingRect(sub)
        if w == 0:
            return None
        if bpp > 1:
            xs = x // bpp
            w = (x + w - 1) // bpp - xs + 1
            x = xs
        return x + x0, y + y0, w, h

    def _ball_box(self, plane: np.ndarray) -> tuple[int, int, int, int] | None:
        """The ball's box this frame: window around the prediction, then the whole field."""
        max_w, max_h = self._max_w, self._max_h
        top, bottom, left, right = self._area
        self._box_rows = (top, bottom)
        tr = self.tracker
        pred = tr.predict()
        if pred is not None:
            mx = int(2 * abs(tr.vx)) + self._margin_x
            my = int(2 * abs(tr.vy)) + self._margin_y
            px, py = int(pred[0]), int(pred[1])
            y0 = py - my if py - my > top else top
            y1 = py + my + 1 if py + my + 1 < bottom else bottom
            x0 = px - mx if px - mx > left else left
            x1 = px + mx + 1 if px + mx + 1 < right else right
            if y0 < y1 and x0 < x1:
                box = self._search(plane, y0, y1, x0, x1)
                if box is not None:
                    bx, by, bw, bh = box
                    if (bw <= max_w and bh <= max_h
                            and (bx > x0 or x0 == left) and (bx + bw < x1 or x1 == right)
                            and (by > y0 or y0 == top) and (by + bh < y1 or y1 == bottom)):
                        return box
        box = self._search(plane, top, bottom, left, right)
        if box is not None and (box[2] > max_w or box[3] > max_h):
            # Several things differ from the model: stale bricks, or a brick
            # vanishing next to the ball. Rebuild, then separate the blobs.
            self._rebuild_bricks(plane)
            box = self._search(plane, top, bottom, left, right)
            if box is not None and (box[2] > max_w or box[3] > max_h):
                box = self._pick_blob(plane, top, bottom, left, right, pred)
        if box is None:  # the ball under the paddle, after a miss
            p = self.params
            box = self._search(plane, p.paddle_row + 1, p.below_paddle_bottom, left, right)
            if box is not None and (box[2] > max_w or box[3] > max_h):
                box = None
            self._box_rows = (p.paddle_row + 1, p.below_paddle_bottom)
        return box

    def _pick_blob(self, plane: np.ndarray, top: int, bottom: int, left: int, right: int,
                   pred: tuple[float, float] | None) -> tuple[int, int, int, int] | None:
        """Contours of the difference image; the ball-sized blob nearest the prediction."""
        bpp = self._bpp
        diff = cv2.absdiff(plane[top:bottom, left * bpp:right * bpp],
                           self._bg[top:bottom, left * bpp:right * bpp])
        if bpp > 1:
            diff = diff.reshape(diff.shape[0], -1, bpp).max(axis=2)
        boxes = find_objects(diff, self._ball_filter, offset=(left, top))
        if not boxes:
            return None
        if pred is None:
            pred = (self.tracker.x, self.tracker.y)
        b = nearest(boxes, *pred)
        assert b is not None
        return b.x, b.y, b.w, b.h

    def _ball_centre(self, box: tuple[int, int, int, int]) -> tuple[float, float]:
        """Centre of a ball box, completing a ball partly hidden.

        A box smaller than the ball is a ball cut by the edge of the searched
        area (the paddle's row, the walls) or hidden in part by a brick of its
        own colour (the brick model says which side); the visible edge away
        from the cut then fixes the centre. Vertically the top edge is used
        (the game sometimes draws the ball one row taller), and in the upper
        part of the screen the ball is drawn higher than it is
        (``ball_drawn_high_above``): y is corrected to the lower part's convention.
        """
        p = self.params
        x, y, w, h = box
        cx = x + (w - 1) / 2.0
        if w < p.ball_width:
            half_w = (p.ball_width - 1) / 2.0
            bg, bpp = self._bg, self._bpp
            if x == p.field_left or (x > 0 and bg[y, (x - 1) * bpp] and not bg[y, (x + w) * bpp]):
                cx = x + w - 1 - half_w  # cut on the left
            elif x + w == p.field_right or bg[y, (x + w) * bpp]:
                cx = x + half_w  # cut on the right
        half_h = (p.ball_height - 1) / 2.0
        cy = y + half_h
        if h < p.ball_height:
            bg, col = self._bg, x * self._bpp
            top, bottom = self._box_rows  # the rows that were searched
            if y + h == bottom or (bg[y + h, col] and not bg[y - 1, col]):
                pass  # cut below: the top edge is right
            elif y == top or bg[y - 1, col]:
                cy = y + h - 1 - half_h  # cut above
            else:
                cy = y + (h - 1) / 2.0
        if y < p.ball_drawn_high_above:
            cy += p.ball_drawn_shift
        return cx, cy

    # ------------------------------------------------------------------ landing

    def _predict_landing(self, x: float, y: float, vx: float, vy: float) -> tuple[float, float]:
        """(landing x, steps) for a ball at (x, y) moving (vx, vy) px/step.

        Along one straight path (one tracker segment, same bricks) the answer
        does not change, except through the velocity estimate, which converges
        like 1/n. So the prediction is computed on the 1st, 2nd, 4th, 8th, ...
        step of a path, and in between reused with its step count running
        down: the brick march stays off the per-frame path.
        """
        p = self.params
        if vy == 0:
            return x, self._max_steps
        if vy > 0 and y >= self._landing_y:
            return x, 0.0
        if vy < 0 and p.ascending == "ball_x":
            c = crossing_horizontal(x, y, vx, vy, p.landing_y, p.ball_x_min, p.ball_x_max,
                                    far_wall_y=p.ball_y_min)
            return x, (c.steps if c is not None else self._max_steps)
        key = (self.tracker.segment, self.brick_version)
        if key != self._landing_key:
            self._landing_key, self._landing_since = key, self.t
            age = 1
        else:
            age = self.t - self._landing_since + 1
            if age & (age - 1) and self._landing_t is not None:
                return self.landing_x, max(0.0, self._landing_t - self.t)
        result = self._compute_landing(x, y, vx, vy)
        if result is None:
            self._landing_t = None
            return x, self._max_steps
        self._landing_t = self.t + result[1]
        return result

    def _compute_landing(self, x: float, y: float, vx: float, vy: float
                         ) -> tuple[float, float] | None:
        p = self.params
        if p.ascending != "bricks" or (vy > 0 and y >= self._below_bricks_y):
            c = crossing_horizontal(x, y, vx, vy, p.landing_y, p.ball_x_min, p.ball_x_max,
                                    far_wall_y=p.ball_y_min)
            return (c.position, c.steps) if c is not None else None
        return march(x, y, vx, vy, self._cells_list, self._field, p.max_bounces)

    # ------------------------------------------------------------------ main

    def perceive(self, frame: np.ndarray) -> dict[str, float]:
        """Signals for one frame (see :data:`SIGNALS`)."""
        plane = self._setup(frame)
        self.t = t = self.t + 1
        self._checked_this_step = False
        if self._bg_count < 0:
            self._rebuild_bricks(plane)
        elif t - self._t_check >= self._check_every:
            self._check_bricks(plane)
        self._find_paddle(plane)

        tracker = self.tracker
        box = self.last_box = self._ball_box(plane)
        tracker.update(self._ball_centre(box) if box is not None else None)
        found = tracker.found
        bx, by = tracker.x, tracker.y
        absent = not found and (tracker.lost or by > self._missed_y)
        if absent:
            if not self._was_absent:
                self._was_absent, self._absent_since = True, t
            vx = vy = 0.0
            if tracker.ever_seen:
                self.landing_x = bx
            else:
                bx, by = self.landing_x, self._landing_y
            self.steps_to_landing = self._max_steps
        else:
            if self._was_absent:
                self._was_absent = False
                if (t - self._absent_since) * self.frameskip > self.params.lost_after_frames:
                    self._t_brick = t  # a new serve (not a ball hidden for a moment)
            vx, vy = tracker.vx, tracker.vy
            if self._vx_step > 0:
                vx = round(vx / self._vx_step) * self._vx_step or vx
            self.landing_x, self.steps_to_landing = self._predict_landing(bx, by, vx, vy)
        if vy <= 0.0:  # rising, or no ball
            self.final_descent = False
        elif not self.final_descent and by >= self._below_bricks_y:
            self.final_descent = True  # once per descent, on the straight path to the paddle
            self._predict_sides(vx, vy)
        px, lx = self.paddle_x, self.landing_x
        self._absent = absent
        signals = {
            "paddle_x": px,
            "paddle_vx": self.paddle_vx,
            "paddle_width": float(self.paddle_width),
            "ball_x": bx,
            "ball_y": by,
            "ball_vx": vx,
            "ball_vy": vy,
            "ball_present": 1.0 if found else 0.0,
            "ball_absent": 1.0 if absent else 0.0,
            "landing_x": lx,
            "steps_to_landing": self.steps_to_landing,
            "ball_descending": 1.0 if vy > 0 else 0.0,
            "ball_dx": bx - px,
            "landing_dx": lx - px,
            "bricks_remaining": float(self.bricks_remaining),
            "steps_since_brick": float(t - self._t_brick),
            "final_descent": 1.0 if self.final_descent else 0.0,
            "left_path_bricks": float(self.left_path_bricks),
            "right_path_bricks": float(self.right_path_bricks),
        }
        self.history.update(px)
        state = self.state
        state.width = self.paddle_width
        state.ball = None if absent else (bx, by, vx, vy)
        if self.catch is not None:
            signals.update(zip(CATCH_SIGNALS, self.catch.values(state)))
        return signals

    def model_state(self, kind: str) -> PaddleBallState:
        """The state of kind ``paddle_ball`` as of the last :meth:`perceive` (the same object,
        updated each frame): what the ``paddle_response`` forward model reads."""
        if kind != STATE:
            raise ValueError(f"the Breakout perceiver reports no state {kind!r} (allowed: "
                             f"{STATE})")
        return self.state

    def annotations(self) -> list[Annotation]:
        """What the last :meth:`perceive` saw: paddle, ball, predicted path, landing point.

        For ``pct record`` only (allocates; never called on the hot path).
        """
        p = self.params
        shapes: list[Annotation] = [BoxMark(self.paddle_left, p.paddle_top, self.paddle_width,
                                        p.paddle_row - p.paddle_top + 1, "paddle")]
        if self._absent:
            return shapes
        tracker = self.tracker
        if tracker.found and self.last_box is not None:
            shapes.append(BoxMark(*self.last_box, "ball"))
        x, y, vx, vy = tracker.x, tracker.y, tracker.vx, tracker.vy
        if vy != 0 and y < p.landing_y:
            points = [(x, y)]
            march(x, y, vx, vy, self._cells_list, self._field, p.max_bounces, points=points)
            shapes.extend(LineMark(x0, y0, x1, y1, "" if i else "path", CYAN, dashed=True)
                          for i, ((x0, y0), (x1, y1)) in enumerate(zip(points, points[1:])))
        shapes.append(PointMark(self.landing_x, p.landing_y, "landing"))
        return shapes

    def _predict_sides(self, vx: float, vy: float) -> None:
        """Bricks each side's outgoing path would hit (the game keeps the speed, sets the side)."""
        p, y, sx, sy = self.params, self._field.landing_y, abs(vx), abs(vy)
        cells, field, bounces, spread = self._cells_list, self._field, p.max_bounces, p.aim_spread
        self.right_path_bricks = path_hits(self.landing_x, y, sx, -sy, cells, field, bounces,
                                           spread)
        self.left_path_bricks = path_hits(self.landing_x, y, -sx, -sy, cells, field, bounces,
                                          spread)


def signals_for(params: BreakoutParams | None) -> dict[str, str]:
    """The signals for ``params``: :data:`SIGNALS`, and :data:`CATCH_SIGNALS` with
    ``catch_chances``."""
    if params is not None and params.catch_chances:
        return {**SIGNALS, **CATCH_SIGNALS}
    return dict(SIGNALS)


def make_perceiver(params: BreakoutParams | None, env: EnvInfo) -> BreakoutPerceiver:
    """The provider's factory: a perceiver for one environment."""
    return BreakoutPerceiver(params, env)
