"""The Breakout plugin's hook implementations (entry point ``pct_breakout.plugin``)."""

from __future__ import annotations

from collections.abc import Callable

from pct_breakout.contact import CATCH_SIGNALS, FORWARD_MODEL, STATES
from pct_breakout.perception import (
    RETIRED_SIGNALS,
    SIGNALS,
    BreakoutParams,
    make_perceiver,
    signals_for,
)
from pct_core.api import ForwardModelEntry, PerceptionProvider, hookimpl

PROVIDER = PerceptionProvider(
    name="breakout",
    signals={**SIGNALS, **CATCH_SIGNALS},
    signals_for=signals_for,
    factory=make_perceiver,
    params_model=BreakoutParams,
    description="Atari Breakout from pixels (RGB or grayscale): paddle, ball among and "
                "beyond the bricks, bricks left, the ball's predicted landing point, and the "
                "target where the paddle meets it (with the loop breaker's contact offset).",
    launch_action="FIRE",
    launch_signal="ball_absent",
    retired_signals=RETIRED_SIGNALS,
    games=("breakout",),
    states=STATES,
)


@hookimpl
def pct_register_perceptions(register: Callable[[PerceptionProvider], None]) -> None:
    """Contribute the ``breakout`` perception."""
    register(PROVIDER)


@hookimpl
def pct_register_forward_models(register: Callable[[ForwardModelEntry], None]) -> None:
    """Contribute the ``paddle_response`` forward model (a lagging paddle meeting the ball)."""
    register(FORWARD_MODEL)
