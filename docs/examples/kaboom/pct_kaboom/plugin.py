"""Kaboom! perception: where the buckets are and where the lowest falling bomb is.

The playing field is a plain green area; everything in it that is not field
green is a bomb (above the buckets) or a bucket (the bucket rows). Both
positions are column means of the non-field pixels in a band of rows, which
costs a few microseconds per frame.
"""

from __future__ import annotations

import numpy as np
from pydantic import BaseModel, ConfigDict, Field

from pct_core.api import EnvInfo, PerceptionProvider, hookimpl


class KaboomParams(BaseModel):
    """Frame geometry of Kaboom! (RGB rows and columns)."""

    model_config = ConfigDict(extra="forbid")
    bomb_rows: tuple[int, int] = Field((53, 146), description="rows searched for bombs")
    bucket_rows: tuple[int, int] = Field((146, 176), description="rows of the buckets")
    columns: tuple[int, int] = Field((8, 152), description="columns of the field")
    field_green: int = Field(126, description="green channel value of the field")


class KaboomPerceiver:
    """Signals ``bucket_x``, ``bomb_x``, ``bomb_present``, ``bomb_absent`` from RGB frames."""

    def __init__(self, params: KaboomParams, env: EnvInfo) -> None:
        self.p = params  # RGB frames: the provider declares requires_obs_type="rgb"
        self.signals = {"bucket_x": 80.0, "bomb_x": 80.0, "bomb_present": 0.0, "bomb_absent": 1.0}

    def reset(self, frame: np.ndarray) -> None:
        self.signals = {"bucket_x": 80.0, "bomb_x": 80.0, "bomb_present": 0.0, "bomb_absent": 1.0}

    def perceive(self, frame: np.ndarray) -> dict[str, float]:
        p, s = self.p, dict(self.signals)
        left = p.columns[0]
        green = frame[:, p.columns[0]:p.columns[1], 1]
        buckets = np.flatnonzero((green[p.bucket_rows[0]:p.bucket_rows[1]] != p.field_green).any(0))
        if 0 < buckets.size < 60:  # a flash of the whole field hides everything
            s["bucket_x"] = float(left + buckets.mean())
        bombs = green[p.bomb_rows[0]:p.bomb_rows[1]] != p.field_green
        rows = np.flatnonzero(bombs.any(1))
        s["bomb_present"] = float(0 < rows.size < 60)
        s["bomb_absent"] = float(rows.size == 0)
        if s["bomb_present"]:
            lowest = rows[-1]
            s["bomb_x"] = float(left + np.flatnonzero(bombs[max(0, lowest - 8):lowest + 1].any(0)).mean())
        self.signals = s
        return s


@hookimpl
def pct_register_perceptions(register):
    register(PerceptionProvider(
        name="kaboom",
        description="Kaboom! buckets and lowest bomb (example plugin)",
        signals={"bucket_x": "centre x of the buckets (px)",
                 "bomb_x": "x of the lowest falling bomb (px)",
                 "bomb_present": "1 while a bomb is falling, else 0",
                 "bomb_absent": "1 while no bomb is falling (press FIRE to start a wave)"},
        factory=KaboomPerceiver,
        params_model=KaboomParams,
        launch_action="FIRE",
        launch_signal="bomb_absent",
        requires_obs_type="rgb",  # `pct validate` refuses a grayscale spec before the game starts
        games=("kaboom",),
    ))
