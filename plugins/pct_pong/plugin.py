"""The Pong plugin's hook implementations (entry point ``pct_pong.plugin``)."""

from __future__ import annotations

from collections.abc import Callable

from pct_core.api import PerceptionProvider, hookimpl
from pct_pong.perception import RETIRED_SIGNALS, SIGNALS, PongParams, make_perceiver

PROVIDER = PerceptionProvider(
    name="pong",
    signals=SIGNALS,
    factory=make_perceiver,
    params_model=PongParams,
    description="Atari Pong from pixels (grayscale or RGB): both paddles, the ball, where it "
                "will cross our paddle's column, and the paddle position that hits it away "
                "from the opponent.",
    launch_action="FIRE",
    launch_signal="serve_needed",
    retired_signals=RETIRED_SIGNALS,
    games=("pong",),
)


@hookimpl
def pct_register_perceptions(register: Callable[[PerceptionProvider], None]) -> None:
    """Contribute the ``pong`` perception."""
    register(PROVIDER)
