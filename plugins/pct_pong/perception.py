"""Pong perception from raw pixels: both paddles, the ball, its crossing and what each shot does.

How it works (every number is a parameter of :class:`PongParams`)
------------------------------------------------------------------
Every object in Pong has its own colour, so each one is found by searching
for one byte value (the *key byte*) in one copy of the field's rows, with
``bytes.find`` / ``bytes.rfind`` (``memchr``: a fraction of a microsecond).
RGB frames are read as a byte plane three times wider
(:func:`pct_perception.image.byte_plane`); grayscale frames as they are. The
key byte of a colour is its grayscale value, or for RGB one channel value that
no other colour of the game has in that channel.

* **Paddles** - the first and last byte of the paddle's colour in the field
  rows: its top and bottom rows (the ball covers at most its inner column, so
  both stay visible). A paddle partly hidden behind the top border is
  recognised by its short run starting at the field's first row; its centre
  then comes from the visible bottom (behind the bottom border the top is
  visible anyway).
* **Ball** - the first and last byte of the ball's colour in the field rows
  (the borders are also white, so they are outside the search): top-left and
  bottom-right of the ball. Near a wall the ball is partly or wholly behind
  the border; the visible end gives its top, and while it is hidden for a few
  frames the model below carries on.
* **Ball motion** - the ball keeps its speed between two paddle hits (1
  px/frame across, 0-3 px/frame up or down) and the walls only flip its
  vertical direction, so each axis is a
  :class:`pct_perception.anchored.AnchoredAxis`: the position at the last
  paddle hit advanced at one of the game's speeds (``ball_speed_x``,
  ``ball_speeds_y``), with wall reflections. The speed is fitted for
  ``fit_frames`` after a hit, then kept; measurements nudge the model
  (``smoothing``) so a pixel of drawing noise (the ball is drawn a row or a
  column off now and then) never changes a prediction. A hit is recognised at
  the ball's turning point near a paddle. Signals ``ball_*`` are the model's.
* **Crossing** - where the ball will cross our paddle's column (ball top at
  ``contact_x``), with wall reflections, in closed form. A ball moving away is
  assumed to come back from the opponent's column with the same vertical
  velocity (a mirror); the prediction is refined when it is actually returned.
  ``crossing_vy`` is the approaching ball's vertical velocity at the crossing (its
  sign flipped by each wall bounce on the way): the game's window for meeting the
  ball lies a few px lower for a ball rising into the paddle than for one falling.
* **Scores** - the two scores are drawn above the field in the paddles' colours, each digit
  a 3 x 5 grid of ``digit_block``-px squares (:data:`DIGIT_FONT`). The perceiver samples the
  centre of every square of each digit (the tens digit is blank below 10) and reports
  ``our_score`` and ``opponent_score``; it decodes them only when those rows change, and
  keeps its last reading if a digit matches no glyph. The screen shows a point a frame or two
  after the game counts it.
* **What each shot would achieve** - the contact offset (ball top - paddle
  top) sets the ball's outgoing angle; :mod:`pct_pong.strategy` models the
  opponent (it follows the ball at a limited speed) and tabulates, for every
  contact row and each shot (``shots``: offset and outgoing speed), by how many
  px the opponent would miss it. ``shot_margin_<i>`` is that margin for shot
  ``i`` at the predicted crossing (-1000 for a shot our paddle cannot reach,
  or that is not given). A spec may get the same margins from the core's
  look-ahead instead (forward model ``opponent_margin``, :mod:`pct_pong.shots`,
  on the state ``ball_crossing`` this perceiver reports).
* **The paddle's presses** - the agent reports each action it takes (``note_action``, an
  efference copy); the perceiver keeps the presses and our paddle's top rows seen after them
  and, with the ball's crossing, reports them as the state ``paddle_crossing``, which the
  forward model ``paddle_window`` (:mod:`pct_pong.contact`) reads to give the chance that a
  plan of presses meets the ball (``pong-v5.yaml``'s look-ahead ``catch``).

The perceiver chooses nothing: which shot to play, keeping it near contact,
and varying the safe shot from return to return are units of the hierarchy
(``hierarchies/pong.yaml``: ``lock``, ``shot``, ``variation``, ``offset``,
``contact``); ``contact``'s output, the paddle top wanted at contact, sets the
tree's references.

Frame counts in parameters are emulator frames; the perceiver converts them
to steps with the environment's frameskip. Signals are in steps.

The perceiver never reads RAM; the tests use RAM as an independent oracle.
"""

from __future__ import annotations

import math
from typing import Annotated, Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, Strict, model_validator

from pct_core.api import (
    Annotation,
    BoxMark,
    EnvInfo,
    LineMark,
    PointMark,
    refuse_moved_params,
)
from pct_perception.anchored import AnchoredAxis
from pct_perception.image import Region, byte_plane
from pct_perception.paddle_contact import PaddleHistory
from pct_pong.contact import STATE as PADDLE_STATE
from pct_pong.contact import PaddleCrossingState
from pct_pong.shots import STATE, CrossingState
from pct_pong.strategy import INFEASIBLE, OpponentModel, Shot, ShotTable

Colour = Annotated[tuple[int, int, int], Strict(False)]

SIGNALS: dict[str, str] = {
    "paddle_y": "our (right, green) paddle's centre y (px, + is down)",
    "paddle_vy": "our paddle's velocity (px per step, + is down)",
    "ball_x": "ball centre x (px), from the ball's motion model (carried on while it is hidden "
              "for a few frames; last known when absent)",
    "ball_y": "ball centre y (px)",
    "ball_vx": "ball velocity x (px per step, + is towards our paddle)",
    "ball_vy": "ball velocity y (px per step, + is down)",
    "ball_present": "1 if the ball was seen in this frame, else 0",
    "ball_absent": "1 if no ball is in play (between points), else 0",
    "serve_needed": "1 if the ball has been absent longer than the game's own serve delay "
                    "(serve_wait_frames): press FIRE; Pong serves by itself, so normally 0",
    "crossing_y": "predicted ball centre y where it reaches our paddle's column (px), with wall "
                  "reflections; a ball moving away is mirrored at the opponent's column",
    "steps_to_crossing": "steps until the ball reaches our paddle's column (0 when absent)",
    "crossing_vy": "the ball's vertical velocity when it reaches our paddle's column (px per "
                   "step, + is down; after any wall reflection on the way); 0 while it moves "
                   "away or is absent",
    "opponent_y": "the opponent's (left, orange) paddle centre y (px)",
    "ball_approaching": "1 while the ball moves towards our paddle, else 0",
    **{f"shot_margin_{i}": f"predicted px by which the opponent misses shot {i} of the shots "
       "parameter played at the predicted crossing (< 0: it returns it; -1000: our paddle "
       "cannot reach it, or no such shot)" for i in range(4)},
    "rally_hits": "returns by our paddle since the ball was served",
    "our_score": "our score as the screen shows it (the right-hand, green digits); the last "
                 "reading while the digits cannot be read",
    "opponent_score": "the opponent's score as the screen shows it (the left-hand, orange "
                      "digits); the last reading while the digits cannot be read",
}

DIGIT_FONT: dict[str, int] = {
    "####.##.##.####": 0, ".#..#..#..#..#.": 1, "###..#####..###": 2, "###..#.##..####": 3,
    "#.##.####..#..#": 4, "####..###..####": 5, "#..#..####.####": 6, "###..#..#..#..#": 7,
    "####.#####.####": 8, "####.####..#..#": 9,
}
"""Pong's score glyphs: the 3 x 5 squares of a digit, row by row ("#" drawn, "." not)."""
BLANK_DIGIT = "." * 15

MAX_SHOTS = 4
"""Shots whose margins are signals (``shot_margin_0`` .. ``shot_margin_3``)."""
MOVED_TO_HIERARCHY = ("min_margin", "lock_frames", "safe_variation")
"""Parameters of the 0.1 perceiver that chose the shot (now units of the hierarchy)."""
WHERE_THEY_WENT = ("the shot is chosen by units of the hierarchy now (see the units lock, shot, "
                   "variation, offset and contact in hierarchies/pong.yaml)")
RETIRED_SIGNALS = {name: WHERE_THEY_WENT for name in ("target_y", "target_dy", "shot",
                                                       "shot_margin")}
"""0.1 signals that carried the perceiver's choice; a spec reading them is told where it went."""


class ShotParams(BaseModel):
    """A way of hitting the ball: aim at this contact offset, it leaves at this speed."""

    model_config = ConfigDict(extra="forbid", frozen=True, strict=True, allow_inf_nan=False)

    name: str
    offset: float = Field(description="ball top - paddle top at contact (px)")
    vy: float = Field(description="outgoing vertical speed (px per frame, + is down)")


def _default_shots() -> list[ShotParams]:
    return [ShotParams(name="middle", offset=6.0, vy=0.0),
            ShotParams(name="top_edge", offset=0.0, vy=-2.0),
            ShotParams(name="bottom_edge", offset=12.0, vy=2.0)]


class PongParams(BaseModel):
    """Parameters of the Pong perceiver; the defaults are the game's geometry and behaviour.

    Coordinates are pixels of the full 210x160 frame (rows ``y``, columns
    ``x``); ranges are half-open. Colours are RGB.
    """

    model_config = ConfigDict(extra="forbid", frozen=True, strict=True, allow_inf_nan=False)

    field_top: int = Field(34, ge=0, description="first row below the top border")
    field_bottom: int = Field(194, description="first row of the bottom border")
    paddle_height: int = Field(16, ge=1, description="paddle height (both paddles), px")
    ball_height: int = Field(4, ge=1)
    paddle_colour: Colour = (92, 186, 92)
    opponent_colour: Colour = (213, 130, 74)
    ball_colour: Colour = (236, 236, 236)
    background_colour: Colour = (144, 72, 17)
    contact_x: float = Field(139.0, description="ball's left column when it touches our paddle")
    opponent_contact_x: float = Field(20.0, description="ball's left column when it touches the "
                                      "opponent's paddle")
    wall_top: float = Field(31.0, description="reflection line of the ball's top row, top wall")
    wall_bottom: float = Field(192.0, description="reflection line of the ball's top row, "
                               "bottom wall")
    ball_speed_x: float = Field(1.0, gt=0, description="the ball's horizontal speed, px per frame")
    ball_speeds_y: tuple[float, ...] = Field((0.0, 1.0, 2.0, 3.0), min_length=1, strict=False,
                                             description="the ball's possible vertical speeds "
                                             "(px per frame), for re-fitting its velocity")
    refit_tolerance: float = Field(1.5, ge=0, description="px a measurement may differ from "
                                   "the ball's modelled position before its speed is re-fitted "
                                   "or its anchor moved (pct_perception.anchored)")
    smoothing: float = Field(0.15, ge=0, lt=1, description="fraction of a measurement's "
                             "disagreement with the ball's model that corrects the model "
                             "(averages out a pixel of drawing noise)")
    fit_frames: int = Field(8, ge=1, description="frames after a paddle hit during which the "
                            "ball's vertical speed is fitted; then it is kept until the next hit")
    reversal_px: float = Field(2.0, gt=0, description="px the ball must come back from its "
                               "turning point to count as hit by a paddle")
    reversal_zone: float = Field(12.0, ge=0, description="a turning point counts as a paddle hit "
                                 "only this close (px) to a paddle's contact column")
    paddle_velocity_frames: int = Field(2, ge=1, description="frames over which the paddle "
                                        "velocity is measured (the paddle moves every 2nd frame)")
    lost_after_frames: int = Field(4, ge=0, description="frames unseen (e.g. behind a border) "
                                   "before the ball counts as absent")
    serve_wait_frames: int = Field(240, ge=1, description="frames of absence after which a "
                                   "serve is needed (serve_needed = 1)")
    paddle_top_range: tuple[float, float] = Field((24.0, 190.0), strict=False,
                                                  description="lowest and highest top row our "
                                                  "paddle can reach")
    shots: list[ShotParams] = Field(default_factory=_default_shots, min_length=1,
                                    max_length=4, description="the shots whose opponent "
                                    "margins are reported (shot_margin_0 ..); the hierarchy "
                                    "chooses among them")
    away_target: Literal["mirror", "centre"] = Field("mirror", description="where the paddle "
                                                     "waits while the ball moves away: at the "
                                                     "mirrored crossing, or at the field's "
                                                     "centre (every return then starts with a "
                                                     "move, which sticky actions randomise)")
    score_top: int = Field(1, ge=0, description="first row of the score digits")
    digit_block: int = Field(4, ge=1, description="side of one square of a score digit, px")
    our_digits_x: tuple[int, int] = Field((100, 116), strict=False, description="left columns "
                                          "of our score's tens and ones digits")
    opponent_digits_x: tuple[int, int] = Field((20, 36), strict=False, description="left "
                                               "columns of the opponent's tens and ones digits")
    opponent_speed: float = Field(1.75, gt=0, description="opponent paddle's mean speed, px/frame")
    opponent_aim: float = Field(-1.0, description="opponent paddle top - ball top once it has "
                                "caught up with the ball (px)")
    opponent_reach_frames: int = Field(0, ge=0, description="frames after the ball has reached "
                                       "opponent_contact_x during which the opponent's paddle "
                                       "can still meet it (the paddle is 4 px wide; the game "
                                       "lets it return a ball up to 4 px past that column); a "
                                       "shot's margin is the smallest gap over them; 0: the gap "
                                       "at that column only")

    @model_validator(mode="before")
    @classmethod
    def _refuse_moved(cls, value: object) -> object:
        return refuse_moved_params(value, MOVED_TO_HIERARCHY, WHERE_THEY_WENT)

    @model_validator(mode="after")
    def _consistent(self) -> PongParams:
        if not 0 <= self.field_top < self.field_bottom <= 210:
            raise ValueError("need 0 <= field_top < field_bottom <= 210")
        if not self.opponent_contact_x < self.contact_x:
            raise ValueError("need opponent_contact_x < contact_x (we play on the right)")
        if not self.wall_top < self.wall_bottom:
            raise ValueError("need wall_top < wall_bottom")
        digits_bottom = self.score_top + 5 * self.digit_block
        if digits_bottom > self.field_top:
            raise ValueError("the score digits (score_top + 5 * digit_block rows) must end above "
                             "field_top")
        for x in (*self.our_digits_x, *self.opponent_digits_x):
            if not 0 <= x <= 160 - 3 * self.digit_block:
                raise ValueError(f"a score digit at column {x} does not fit in the 160-px frame")
        if self.paddle_top_range[0] > self.paddle_top_range[1]:
            raise ValueError("paddle_top_range must be (low, high) with low <= high")
        return self


def key_bytes(colour: Colour, others: list[Colour], obs_type: str) -> tuple[int, int]:
    """``(channel, value)`` identifying ``colour`` among ``others`` in one byte of a pixel.

    Grayscale: channel 0 and the colour's luminance (as the ALE computes it).
    RGB: the first channel whose value no other colour has in that channel.
    """
    if obs_type == "grayscale":
        def grey(c: Colour) -> int:
            return int(round(0.299 * c[0] + 0.587 * c[1] + 0.114 * c[2]))
        value = grey(colour)
        if any(grey(o) == value for o in others):
            raise ValueError(f"colour {colour} has the same grayscale value as another colour")
        return 0, value
    for channel in range(3):
        if all(o[channel] != colour[channel] for o in others):
            return channel, colour[channel]
    raise ValueError(f"colour {colour} cannot be told apart from {others} by one channel")


class PongPerceiver:
    """Turns Pong frames (grayscale or RGB) into the signals of :data:`SIGNALS`."""

    def __init__(self, params: PongParams | None = None, env: EnvInfo | None = None) -> None:
        p = self.params = params or PongParams()
        self.frameskip = fs = max(1, env.frameskip if env is not None else 1)
        self.obs_type = env.obs_type if env is not None else "grayscale"
        self.field = Region(p.field_top, p.field_bottom, 0, 160)
        colours = [p.paddle_colour, p.opponent_colour, p.ball_colour, p.background_colour]

        def others(c: Colour) -> list[Colour]:
            return [o for o in colours if o != c]

        self._bpp = 1 if self.obs_type == "grayscale" else 3
        self._row_bytes = 160 * self._bpp
        paddle = key_bytes(p.paddle_colour, others(p.paddle_colour), self.obs_type)
        opponent = key_bytes(p.opponent_colour, others(p.opponent_colour), self.obs_type)
        ball = key_bytes(p.ball_colour, others(p.ball_colour), self.obs_type)
        if self._bpp == 3:  # the field is searched in every channel: keys must be unique bytes
            for key, colour in ((paddle, p.paddle_colour), (opponent, p.opponent_colour),
                                (ball, p.ball_colour)):
                if any(key[1] in o for o in others(colour)):
                    raise ValueError(f"no byte value tells colour {colour} apart in RGB frames")
        self._paddle_byte, self._opp_byte, self._ball_byte = (
            bytes([paddle[1]]), bytes([opponent[1]]), bytes([ball[1]]))
        # Score digits: the rows through the squares' centres (a digit that changes changes
        # one of them), and the byte offsets in those rows of every square's centre.
        half = p.digit_block // 2
        self._score_rows = slice(p.score_top + half, p.score_top + 5 * p.digit_block,
                                 p.digit_block)

        def squares(x0: int, channel: int) -> list[int]:
            return [r * self._row_bytes
                    + (x0 + c * p.digit_block + half) * self._bpp + channel
                    for r in range(5) for c in range(3)]

        self._score_digits = [  # (tens squares, ones squares, key byte value) per player
            (squares(p.our_digits_x[0], paddle[0]), squares(p.our_digits_x[1], paddle[0]),
             paddle[1]),
            (squares(p.opponent_digits_x[0], opponent[0]),
             squares(p.opponent_digits_x[1], opponent[0]), opponent[1])]
        self._frame_shape: tuple[int, ...] = ()
        self._plane_shape: tuple[int, ...] = ()
        # The ball's two axes; speeds per step.
        tol, fit = p.refit_tolerance, max(1, math.ceil(p.fit_frames / fs))
        self.ball_x_axis = AnchoredAxis([p.ball_speed_x * fs], tolerance=tol, fit_steps=fit,
                                        smoothing=p.smoothing)
        self.ball_y_axis = AnchoredAxis([s * fs for s in p.ball_speeds_y], p.wall_top,
                                        p.wall_bottom, tolerance=tol, fit_steps=fit,
                                        smoothing=p.smoothing)
        self._reversal_px = p.reversal_px
        self._turn_right = p.contact_x - p.reversal_zone
        self._turn_left = p.opponent_contact_x + p.reversal_zone
        self._vel_steps = max(1, math.ceil(p.paddle_velocity_frames / fs))
        self._lost_after = max(1, math.ceil(p.lost_after_frames / fs))
        self._serve_wait = max(1, math.ceil(p.serve_wait_frames / fs))
        # The shots and the opponent model, tabulated once.
        self.shots = [Shot(s.name, s.offset, s.vy) for s in p.shots]
        frames = int(round(p.contact_x - p.opponent_contact_x) / p.ball_speed_x)
        model = OpponentModel(speed=p.opponent_speed, aim=p.opponent_aim,
                              paddle_height=p.paddle_height, ball_height=p.ball_height,
                              wall_top=p.wall_top, wall_bottom=p.wall_bottom, frames=frames,
                              reach_frames=p.opponent_reach_frames)
        self.table = ShotTable(self.shots, model, math.floor(p.wall_top),
                               math.ceil(p.wall_bottom), paddle_top_range=p.paddle_top_range)
        self.state = CrossingState(model, (math.floor(p.wall_top), math.ceil(p.wall_bottom)),
                                   p.paddle_top_range)
        """What the ``opponent_margin`` forward model reads (:meth:`model_state`)."""
        self.history = PaddleHistory(env.action_meanings if env is not None and
                                     env.action_meanings else ("NOOP",))
        """The presses the agent reports (``note_action``) and our paddle's top rows seen."""
        self.note_action = self.history.note_action
        self.paddle_state = PaddleCrossingState(self.history, p.paddle_top_range)
        """What the ``paddle_window`` forward model reads (:meth:`model_state`)."""
        self._missing_shots = [INFEASIBLE] * (MAX_SHOTS - len(self.shots))
        self._half_paddle = (p.paddle_height - 1) / 2.0
        self._half_ball = (p.ball_height - 1) / 2.0
        self._centre_y = (p.field_top + p.field_bottom - 1) / 2.0
        self._away_centre = p.away_target == "centre"
        self._field_rows = slice(p.field_top, p.field_bottom)
        self._paddle_height = p.paddle_height
        self._top_offset = p.field_top + self._half_paddle  # field row of a top -> centre row
        self.reset(None)

    # ------------------------------------------------------------------ state

    def reset(self, frame: np.ndarray | None) -> None:
        """Forget everything; read the paddles from ``frame`` if given."""
        self.t = 0
        self.paddle_y = self.opponent_y = self._centre_y
        self._paddle_hist = [self._centre_y] * (self._vel_steps + 1)
        self.paddle_vy = 0.0
        self.ball_x = 80.0
        self.ball_top = self._centre_y - self._half_ball
        self.ball_vx = self.ball_vy = 0.0
        self.ball_x_axis.restart(0, self.ball_x)
        self.ball_y_axis.restart(0, self.ball_top)
        self._t_seen = -(1 << 30)
        self._turn = (0, self.ball_x, self.ball_top)
        self._tracking = False
        self._absent_since = 0
        self.crossing_top = self.state.crossing_top = self.ball_top
        self.steps_to_crossing = 0.0
        self.rally_hits = 0
        """Returns by our paddle since the ball was served."""
        self._score_bytes = b""
        self.our_score = self.opponent_score = 0.0
        self.history.reset()
        self.paddle_state.approaching = False
        if frame is not None:
            plane = self._plane(frame)
            self._read_paddles(plane[self.params.field_top:self.params.field_bottom].tobytes())
            self._paddle_hist = [self.paddle_y] * (self._vel_steps + 1)
            self._read_scores(plane)

    def _plane(self, frame: np.ndarray) -> np.ndarray:
        if frame.shape != self._frame_shape:
            plane, bpp = byte_plane(frame)
            if bpp != self._bpp:
                raise ValueError(f"perceiver built for {self.obs_type} frames, got shape "
                                 f"{frame.shape}")
            self.field.check_fits(frame.shape)
            self._frame_shape = frame.shape
            self._plane_shape = plane.shape
            return plane
        return frame if self._bpp == 1 else frame.reshape(self._plane_shape)

    # --------------------------------------------------------------- objects

    def _read_scores(self, plane: np.ndarray) -> None:
        """Both scores from the digits' centre rows, decoded only when those rows have changed."""
        rows = plane[self._score_rows].tobytes()
        if rows == self._score_bytes:
            return
        self._score_bytes = rows
        scores = []
        for tens_at, ones_at, key in self._score_digits:
            tens = "".join("#" if rows[i] == key else "." for i in tens_at)
            ones = DIGIT_FONT.get("".join("#" if rows[i] == key else "." for i in ones_at))
            tens_value = 0 if tens == BLANK_DIGIT else DIGIT_FONT.get(tens)
            scores.append(None if ones is None or tens_value is None else 10 * tens_value + ones)
        if scores[0] is not None:
            self.our_score = float(scores[0])
        if scores[1] is not None:
            self.opponent_score = float(scores[1])

    def _paddle_centre(self, field: bytes, key: bytes, last: float) -> float:
        """Centre row of the paddle whose key byte is ``key`` (``last`` if not visible)."""
        first = field.find(key)
        if first < 0:
            return last
        row_bytes, p = self._row_bytes, self.params
        top, bottom = first // row_bytes, field.rfind(key) // row_bytes
        if top == 0 and bottom + 1 < p.paddle_height:
            top = bottom - (p.paddle_height - 1)  # partly hidden behind the top border
        return p.field_top + top + self._half_paddle

    def _read_paddles(self, field: bytes) -> None:
        self.paddle_y = self._paddle_centre(field, self._paddle_byte, self.paddle_y)
        self.opponent_y = self._paddle_centre(field, self._opp_byte, self.opponent_y)

    # ------------------------------------------------------------- perceive

    def perceive(self, frame: np.ndarray) -> dict[str, float]:
        p = self.params
        if self._bpp == 1 and frame.shape == self._frame_shape:
            plane = frame  # the hot path
        else:
            plane = self._plane(frame)
        self.t = t = self.t + 1
        self._read_scores(plane)
        # One copy of the field rows; every object is found in it by its key byte.
        field = plane[self._field_rows].tobytes()
        row_bytes = self._row_bytes
        key = self._paddle_byte
        first = field.find(key)
        if first >= 0:  # our paddle (inlined _paddle_centre: this runs every frame)
            top, bottom = first // row_bytes, field.rfind(key) // row_bytes
            if top == 0 and bottom + 1 < self._paddle_height:
                top = bottom - self._paddle_height + 1  # partly hidden behind the top border
            self.paddle_y = self._top_offset + top
        paddle_y = self.paddle_y
        key = self._opp_byte
        first = field.find(key)
        if first >= 0:
            top, bottom = first // row_bytes, field.rfind(key) // row_bytes
            if top == 0 and bottom + 1 < self._paddle_height:
                top = bottom - self._paddle_height + 1
            self.opponent_y = self._top_offset + top
        hist = self._paddle_hist
        hist.append(paddle_y)
        del hist[0]
        self.paddle_vy = (paddle_y - hist[0]) / self._vel_steps

        # The ball: first and last byte of its colour.
        i = field.find(self._ball_byte)
        present = i >= 0
        if present:
            row_bytes = self._row_bytes
            top_row, bottom_row = i // row_bytes, field.rfind(self._ball_byte) // row_bytes
            x = float((i % row_bytes) // self._bpp)
            if top_row == 0 and bottom_row + 1 < p.ball_height:
                top = float(p.field_top + bottom_row - (p.ball_height - 1))  # behind the border
            else:
                top = float(p.field_top + top_row)
            self._track(t, x, top)
        elif self._tracking and t - self._t_seen <= self._lost_after:
            pass  # briefly hidden (behind a border): the model carries on
        elif self._tracking:
            self._tracking = False
            self._absent_since = t
        absent = not self._tracking
        serve_needed = absent and t - self._absent_since >= self._serve_wait

        # The ball's modelled state now, its crossing of our paddle's column.
        crossing_vy = 0.0
        if absent:
            crossing = self._centre_y - self._half_ball
            steps = 0.0
            vx = vy = 0.0
        else:
            self.ball_x, vx = self.ball_x_axis.state(t)
            self.ball_top, vy = self.ball_y_axis.state(t)
            if vx > 0.0:
                steps = (p.contact_x - self.ball_x) / vx
                if steps < 0.0:
                    steps = 0.0
                crossing, crossing_vy = self.ball_y_axis.state(t + steps)
            elif vx < 0.0:  # moving away: mirrored at the opponent's column
                steps = ((self.ball_x - p.opponent_contact_x)
                         + (p.contact_x - p.opponent_contact_x)) / -vx
                crossing = (self._centre_y - self._half_ball if self._away_centre
                            else self.ball_y_axis.position(t + steps))
            else:
                steps = 0.0
                crossing = self.ball_top
        self.ball_vx, self.ball_vy = vx, vy
        self.crossing_top = self.state.crossing_top = crossing
        self.steps_to_crossing = steps
        self.history.update(paddle_y - self._half_paddle)
        paddle_state = self.paddle_state
        paddle_state.approaching = vx > 0.0
        paddle_state.crossing_top, paddle_state.steps_to_crossing = crossing, steps
        paddle_state.crossing_vy = crossing_vy
        margins = self.table.row_margins(crossing)
        signals = {
            "paddle_y": paddle_y,
            "paddle_vy": self.paddle_vy,
            "ball_x": self.ball_x + 0.5,
            "ball_y": self.ball_top + self._half_ball,
            "ball_vx": vx,
            "ball_vy": vy,
            "ball_present": 1.0 if present else 0.0,
            "ball_absent": 1.0 if absent else 0.0,
            "serve_needed": 1.0 if serve_needed else 0.0,
            "crossing_y": crossing + self._half_ball,
            "steps_to_crossing": steps,
            "crossing_vy": crossing_vy,
            "opponent_y": self.opponent_y,
            "ball_approaching": 1.0 if vx > 0.0 else 0.0,
            "rally_hits": float(self.rally_hits),
            "our_score": self.our_score,
            "opponent_score": self.opponent_score,
        }
        for i, margin in enumerate(margins + self._missing_shots):
            signals[f"shot_margin_{i}"] = margin
        return signals

    def model_state(self, kind: str) -> CrossingState | PaddleCrossingState:
        """The state of kind ``ball_crossing`` (what the ``opponent_margin`` forward model
        reads) or ``paddle_crossing`` (``paddle_window``'s) as of the last :meth:`perceive`
        (the same object, updated each frame)."""
        if kind == STATE:
            return self.state
        if kind == PADDLE_STATE:
            return self.paddle_state
        raise ValueError(f"the Pong perceiver reports no state {kind!r} (allowed: {STATE}, "
                         f"{PADDLE_STATE})")

    def annotations(self) -> list[Annotation]:
        """What the last frame showed, for ``pct record`` (never called on the hot path)."""
        p = self.params
        half = self._half_paddle
        paddle_x = p.contact_x + 1.0  # the ball's left column touches our paddle's left side
        shapes: list[Annotation] = [
            BoxMark(paddle_x, self.paddle_y - half, 4, p.paddle_height, "paddle"),
            BoxMark(p.opponent_contact_x - 4.0, self.opponent_y - half, 4, p.paddle_height,
                "opponent"),
        ]
        if self._tracking:
            ball_y = self.ball_top + self._half_ball
            crossing_y = self.crossing_top + self._half_ball
            shapes.append(BoxMark(self.ball_x, self.ball_top, 2, p.ball_height, "ball"))
            if self.ball_vx > 0.0:
                shapes.append(LineMark(self.ball_x + 1.0, ball_y, p.contact_x, crossing_y, "path",
                                   dashed=True))
            shapes.append(PointMark(p.contact_x, crossing_y, "crossing"))
        return shapes

    def _track(self, t: int, x: float, top: float) -> None:
        """Feed a ball measurement to both axes; restart their fits at a paddle hit.

        The ball keeps its speed between two paddle hits and the walls only flip
        its vertical velocity, so each axis is an
        :class:`~pct_perception.anchored.AnchoredAxis` (speeds: ``ball_speed_x``
        and ``ball_speeds_y``). A paddle hit is recognised at the ball's turning
        point, only near a paddle and once the ball is ``reversal_px`` back from
        it, so a pixel of drawing noise never restarts the fits; both then
        restart from the turning point.
        """
        xa, ya = self.ball_x_axis, self.ball_y_axis
        if not self._tracking:
            self._tracking = True
            self.rally_hits = 0
            xa.restart(t, x)
            ya.restart(t, top)
            self._turn = (t, x, top)
        else:
            vx = xa.velocity
            t_e, x_e, y_e = self._turn
            if vx > 0.0 and x >= x_e or vx < 0.0 and x <= x_e:  # still going: the turn is ahead
                self._turn = (t, x, top)
            elif (vx > 0.0 and x <= x_e - self._reversal_px and x_e >= self._turn_right
                  or vx < 0.0 and x >= x_e + self._reversal_px and x_e <= self._turn_left):
                xa.restart(t_e, x_e, -vx)
                ya.restart(t_e, y_e, ya.velocity)
                self._turn = (t, x, top)
                if vx > 0.0:
                    self.rally_hits += 1
            xa.update(t, x)
            ya.update(t, top)
        self._t_seen = t


def make_perceiver(params: PongParams | None, env: EnvInfo) -> PongPerceiver:
    """The provider's factory: ``factory(params, env_info) -> Perceiver``."""
    return PongPerceiver(params or PongParams(), env)
