"""The objects plugin's hook implementations (entry point ``pct_objects.plugin``)."""

from __future__ import annotations

from collections.abc import Callable

from pct_core.api import PerceptionProvider, hookimpl
from pct_objects.params import ObjectsParams
from pct_objects.perception import ObjectsPerceiver, documented_signals, signals_for

PROVIDER = PerceptionProvider(
    name="objects",
    signals=documented_signals(),
    signals_for=signals_for,
    factory=ObjectsPerceiver,
    params_model=ObjectsParams,
    description="Generic objects by colour and region, configured in YAML: every object's "
                "position, velocity and presence, the player along its axis, and where the "
                "target will cross the player's line (see docs/new-game.md).",
)


@hookimpl
def pct_register_perceptions(register: Callable[[PerceptionProvider], None]) -> None:
    """Contribute the ``objects`` perception."""
    register(PROVIDER)
