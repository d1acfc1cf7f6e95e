"""Space Invaders perception: where the laser cannon is, and the invader column nearest to it.

The field is black. The cannon is the only pixels of its own green in the
cannon rows; invaders are the pixels of the invader colour above them. The
invader target is the run of invader columns nearest to the cannon (its
centre) that no shield covers: a shot fired under it hits the lowest invader
of that column. Shots and bombs share one grey; the game draws them on
alternate frames, so a grey mark is a bomb when it is lower than the mark in
its column ``flicker`` steps before. While a bomb is about to hit the cannon,
the place to be (``target_x``) is beside it instead of under the invaders. Everything is a
few numpy reductions over a band of rows, so it costs microseconds per frame.
"""

from __future__ import annotations

import numpy as np
from pydantic import BaseModel, ConfigDict, Field

from pct_core.api import (CYAN, GREEN, MAGENTA, EnvInfo, LineMark, PerceptionProvider, PointMark,
                          hookimpl)


class SpaceInvadersParams(BaseModel):
    """Frame geometry and colours of Space Invaders (RGB rows and columns)."""

    model_config = ConfigDict(extra="forbid")
    invader_rows: tuple[int, int] = Field((20, 185), description="rows searched for invaders")
    cannon_rows: tuple[int, int] = Field((185, 195), description="rows of the laser cannon")
    shield_rows: tuple[int, int] = Field((157, 175), description="rows of the shields")
    invader_colour: tuple[int, int, int] = Field((134, 134, 29), description="RGB of the invaders")
    cannon_colour: tuple[int, int, int] = Field((50, 132, 50), description="RGB of the cannon")
    shield_colour: tuple[int, int, int] = Field((181, 83, 40), description="RGB of the shields")
    shot_colour: tuple[int, int, int] = Field((142, 142, 142), description="RGB of shots and bombs")
    flicker: int = Field(2, ge=1, description="steps between two pictures of the same shot (the "
                         "game draws the cannon's shot and the bombs on alternate frames)")
    danger_rows: int = Field(45, ge=1, description="a falling bomb this many rows above the cannon "
                             "or closer is dodged")
    danger_width: float = Field(7.0, ge=0, description="... if it is this close horizontally (px)")
    dodge: float = Field(14.0, ge=0, description="how far beside a dangerous bomb to stand (px)")


def _mask(band: np.ndarray, colour: tuple[int, int, int]) -> np.ndarray:
    """Pixels of ``band`` (rows x columns x RGB) that have exactly ``colour``."""
    r, g, b = colour
    return (band[..., 0] == r) & (band[..., 1] == g) & (band[..., 2] == b)


def nearest_run_centre(columns: np.ndarray, x: float) -> float:
    """Centre of the run of consecutive ``columns`` (sorted indices) that holds the one nearest ``x``."""
    i = int(np.abs(columns - x).argmin())
    lo = hi = i
    while lo > 0 and columns[lo - 1] == columns[lo] - 1:
        lo -= 1
    while hi < columns.size - 1 and columns[hi + 1] == columns[hi] + 1:
        hi += 1
    return float(columns[lo] + columns[hi]) / 2.0


class SpaceInvadersPerceiver:
    """Signals ``cannon_x``, ``invader_x``, ``target_x``, ``bomb_x``, ... from RGB frames."""

    def __init__(self, params: SpaceInvadersParams, env: EnvInfo) -> None:
        self.p = params  # RGB frames: the provider declares requires_obs_type="rgb"
        self.signals = self._initial()
        self.shots: list[dict[int, int]] = []
        self.danger_left = 0

    @staticmethod
    def _initial() -> dict[str, float]:
        return {"cannon_x": 80.0, "invader_x": 80.0, "target_x": 80.0, "invaders_present": 0.0,
                "bomb_x": 0.0, "bomb_near": 0.0}

    def reset(self, frame: np.ndarray) -> None:
        self.signals = self._initial()
        self.shots = []
        self.danger_left = 0

    def _falling_bombs(self, frame: np.ndarray) -> list[tuple[int, int]]:
        """(x, lowest row) of every shot that moved down since its last picture: the bombs."""
        p = self.p
        top, bottom = p.invader_rows[0], p.cannon_rows[0]
        rows, cols = np.nonzero(_mask(frame[top:bottom], p.shot_colour))
        shots: dict[int, int] = {}
        for y, x in zip(rows.tolist(), cols.tolist()):
            shots[x] = max(shots.get(x, -1), y + top)
        self.shots.append(shots)
        if len(self.shots) <= p.flicker:
            return []
        before = self.shots.pop(0)
        return [(x, y) for x, y in shots.items()
                if any(abs(x - bx) <= 1 and 0 < y - by <= 12 for bx, by in before.items())]

    def perceive(self, frame: np.ndarray) -> dict[str, float]:
        p, s = self.p, dict(self.signals)
        cannon = np.flatnonzero(_mask(frame[p.cannon_rows[0]:p.cannon_rows[1]],
                                      p.cannon_colour).any(0))
        if cannon.size:  # absent while the cannon explodes: keep the last position
            s["cannon_x"] = float(cannon[0] + cannon[-1]) / 2.0
        invaders = _mask(frame[p.invader_rows[0]:p.invader_rows[1]], p.invader_colour).any(0)
        shields = _mask(frame[p.shield_rows[0]:p.shield_rows[1]], p.shield_colour).any(0)
        open_columns = np.flatnonzero(invaders & ~shields)  # a shot there is not stopped by a shield
        columns = open_columns if open_columns.size else np.flatnonzero(invaders)
        s["invaders_present"] = float(columns.size > 0)
        if columns.size:
            s["invader_x"] = nearest_run_centre(columns, s["cannon_x"])
        x = s["cannon_x"]
        dodging = s["bomb_x"] if s["bomb_near"] else None  # the bomb being dodged, if any
        near = [(bx, by) for bx, by in self._falling_bombs(frame)
                if by >= p.cannon_rows[0] - p.danger_rows
                and (abs(bx - x) <= p.danger_width or (dodging is not None
                                                        and abs(bx - dodging) <= 1))]
        if near:  # stand beside the lowest dangerous bomb, on the side the cannon is on
            bx, _ = max(near, key=lambda b: b[1])
            if not s["bomb_near"]:
                s["target_x"] = bx + (p.dodge if x >= bx else -p.dodge)
            s["bomb_x"], s["bomb_near"] = float(bx), 1.0
            self.danger_left = p.flicker  # bombs are drawn on one frame in `flicker`
        elif self.danger_left > 1:
            self.danger_left -= 1
        else:
            self.danger_left = 0
            s["target_x"], s["bomb_near"] = s["invader_x"], 0.0
        self.signals = s
        return s

    def annotations(self):
        """The cannon, the invader column it aims at and where it should be, for ``pct record``."""
        s, p = self.signals, self.p
        return [PointMark(s["cannon_x"], p.cannon_rows[0] + 4.0, "cannon", GREEN, "diamond"),
                LineMark(s["invader_x"], p.invader_rows[0], s["invader_x"], p.cannon_rows[0],
                         "invader", CYAN, dashed=True),
                PointMark(s["target_x"], p.cannon_rows[0] - 2.0, "target", MAGENTA)]


@hookimpl
def pct_register_perceptions(register):
    register(PerceptionProvider(
        name="space_invaders",
        description="Space Invaders laser cannon and the nearest invader column (example plugin)",
        signals={"cannon_x": "centre x of the laser cannon (px)",
                 "invader_x": "centre x of the unshielded invader column nearest the cannon (px)",
                 "target_x": "where the cannon should be: invader_x, or beside a falling bomb "
                             "that would hit it (px)",
                 "invaders_present": "1 while invaders are on the screen, else 0",
                 "bomb_x": "x of the last bomb that threatened the cannon (px)",
                 "bomb_near": "1 while a falling bomb is about to hit the cannon, else 0"},
        factory=SpaceInvadersPerceiver,
        params_model=SpaceInvadersParams,
        requires_obs_type="rgb",
    ))
