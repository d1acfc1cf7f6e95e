"""The Pong plugin's hook implementations (entry point ``pct_pong.plugin``)."""

from __future__ import annotations

from collections.abc import Callable

from pct_core.api import ForwardModelEntry, PerceptionProvider, hookimpl
from pct_pong.perception import RETIRED_SIGNALS, SIGNALS, PongParams, make_perceiver
from pct_pong import contact
from pct_pong.shots import FORWARD_MODEL, STATES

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
    states={**STATES, **contact.STATES},
)


@hookimpl
def pct_register_perceptions(register: Callable[[PerceptionProvider], None]) -> None:
    """Contribute the ``pong`` perception."""
    register(PROVIDER)


@hookimpl
def pct_register_forward_models(register: Callable[[ForwardModelEntry], None]) -> None:
    """Contribute the ``opponent_margin`` forward model (by how much the opponent misses a
    shot) and ``paddle_window`` (the chance that a plan of presses meets the ball)."""
    register(FORWARD_MODEL)
    register(contact.FORWARD_MODEL)
