"""The signals the core itself adds to every spec's signal layout, beside the perception's.

The bottom level perceives its own pressing (``press_rate``, one ``press_rate_<axis>`` per
axis of an actuator with ``axes``) and the agent's clock (``episode_step``, and
``episode_frame`` in emulator frames); a perception plugin may not declare these names.
"""

from __future__ import annotations

from pct_core.spec.model import ActuatorSpec

CORE_SIGNALS = {"press_rate": "the actuator's signed press rate (-1..1), a leaky average of "
                "its own presses: the proprioceptive signal of the bottom level",
                "episode_step": "control steps since the episode began (0 at the first): the "
                "agent's own clock, e.g. for a unit that plays faster as a time limit nears",
                "episode_frame": "emulator frames since the episode began (episode_step times "
                "the env's frameskip, 0 at the first step): the same clock in frames, so a "
                "timer reads the same at frameskip 1 and 4"}
PRESS_RATE_PREFIX = "press_rate_"
"""``press_rate_<axis>``: the press rate of one axis of an actuator with ``axes``."""


def axis_press_rate_signals(actuator: ActuatorSpec) -> dict[str, str]:
    """``press_rate_<axis>`` -> description, one per axis of ``actuator.axes`` (none otherwise)."""
    return {f"{PRESS_RATE_PREFIX}{name}": f"signed press rate (-1..1) of the actuator's "
            f"{name!r} axis" for name in actuator.axes or ()}


def core_signals(actuator: ActuatorSpec) -> dict[str, str]:
    """The signals the core adds for a spec with this actuator: :data:`CORE_SIGNALS` and one
    ``press_rate_<axis>`` per axis."""
    return {**CORE_SIGNALS, **axis_press_rate_signals(actuator)}


def is_reserved_signal(name: str) -> bool:
    """Names a perception provider may not declare: the core signals and ``press_rate_*``."""
    return name in CORE_SIGNALS or name.startswith(PRESS_RATE_PREFIX)
