"""The paper plugin's hook implementations (entry point ``pct_paper.plugin``)."""

from __future__ import annotations

from collections.abc import Callable

from pct_core.api import PerceptionProvider, hookimpl
from pct_paper.perception import (
    BREAKOUT_SIGNALS,
    PONG_SIGNALS,
    RETIRED_SIGNALS,
    BreakoutPaperParams,
    PongPaperParams,
    make_breakout_perceiver,
    make_pong_perceiver,
)

BREAKOUT = PerceptionProvider(
    name="breakout_paper",
    signals=BREAKOUT_SIGNALS,
    factory=make_breakout_perceiver,
    params_model=BreakoutPaperParams,
    description="Breakout as Gulrez & Mansell 2021 perceive it: crop below the bricks, Otsu, "
                "contours; straight-line landing point; target and dead band by ball phase.",
    launch_action="FIRE",
    launch_signal="one_object",
    retired_signals=RETIRED_SIGNALS,
    games=("breakout",),
)

PONG = PerceptionProvider(
    name="pong_paper",
    signals=PONG_SIGNALS,
    factory=make_pong_perceiver,
    params_model=PongPaperParams,
    description="Pong with the paper's Breakout perception transposed to the vertical axis: "
                "crop without the opponent, Otsu, contours, straight-line crossing point.",
    launch_action="FIRE",
    launch_signal="one_object",
    retired_signals=RETIRED_SIGNALS,
    games=("pong",),
)


@hookimpl
def pct_register_perceptions(register: Callable[[PerceptionProvider], None]) -> None:
    """Contribute the ``breakout_paper`` and ``pong_paper`` perceptions."""
    register(BREAKOUT)
    register(PONG)
