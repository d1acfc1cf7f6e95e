"""Control units: reference, perception, comparator, gain and output function.

A unit computes, once per step::

    error  = reference - perception          (the comparator)
    output = f(gain * error)                  (the output function, with state)

and its output becomes the reference of the unit(s) below it. The output
functions are small classes with a ``__call__`` taking ``gain * error`` and a
``reset``; they keep whatever state they need (an integrator's value), so a
unit is fully described by its parameters and resets cleanly between episodes.
"""

from __future__ import annotations

import math
from typing import Protocol

from pct_core.errors import ControlError


class OutputFunction(Protocol):
    """Maps the amplified error ``gain * error`` to the unit's output."""

    def __call__(self, drive: float) -> float: ...

    def reset(self) -> None: ...


def _clip(value: float, low: float, high: float) -> float:
    return low if value < low else high if value > high else value


class Proportional:
    """``output = gain * error``, optionally clipped to ``[low, high]``."""

    __slots__ = ("low", "high")

    def __init__(self, low: float = -math.inf, high: float = math.inf) -> None:
        self.low, self.high = low, high

    def __call__(self, drive: float) -> float:
        return _clip(drive, self.low, self.high)

    def reset(self) -> None:
        pass


class Limit(Proportional):
    """``output = clip(gain * error, low, high)``: proportional with a required limit."""

    __slots__ = ()

    def __init__(self, low: float, high: float) -> None:
        super().__init__(low, high)


class Integrator:
    """``v += gain * error`` each step (pure integration), clipped to ``[low, high]``.

    The clip is also the anti-windup: the stored value never leaves the limit.
    """

    __slots__ = ("low", "high", "value")

    def __init__(self, low: float = -math.inf, high: float = math.inf) -> None:
        self.low, self.high = low, high
        self.value = 0.0

    def __call__(self, drive: float) -> float:
        self.value = _clip(self.value + drive, self.low, self.high)
        return self.value

    def reset(self) -> None:
        self.value = 0.0


class LeakyIntegrator:
    """``v += (gain * error - v) / slow``: a first-order lag towards ``gain * error``.

    ``slow`` >= 1 is the time constant in steps; ``slow == 1`` is proportional.
    This is the classic PCT output function (Powers' "slowing factor").
    """

    __slots__ = ("slow", "low", "high", "value")

    def __init__(self, slow: float, low: float = -math.inf, high: float = math.inf) -> None:
        if not slow >= 1.0:
            raise ValueError(f"slow must be >= 1, got {slow!r}")
        self.slow, self.low, self.high = slow, low, high
        self.value = 0.0

    def __call__(self, drive: float) -> float:
        self.value = _clip(self.value + (drive - self.value) / self.slow, self.low, self.high)
        return self.value

    def reset(self) -> None:
        self.value = 0.0


class Sign:
    """``output = sign(gain * error)``: -1, 0 or +1, with 0 inside ``|drive| <= dead_band``."""

    __slots__ = ("dead_band",)

    def __init__(self, dead_band: float = 0.0) -> None:
        if dead_band < 0:
            raise ValueError(f"dead_band must be >= 0, got {dead_band!r}")
        self.dead_band = dead_band

    def __call__(self, drive: float) -> float:
        if drive > self.dead_band:
            return 1.0
        if drive < -self.dead_band:
            return -1.0
        return 0.0

    def reset(self) -> None:
        pass


def not_finite(unit: ControlUnit, drive: float, output: float | None = None) -> ControlError:
    """The one-line error of ``unit`` whose drive (gain times error) or output is not finite.

    Why: an infinity or NaN in a unit goes on silently otherwise (a ``sign`` or a limit
    turns it back into a finite action), so the episode would be scored on nonsense.
    """
    if output is None:
        what = (f"gain {unit.gain:g} times error {unit.error:g} "
                f"(reference {unit.reference:g} - perception {unit.perception:g}) is {drive:g}")
    else:
        what = f"its output function turned {drive:g} into {output:g}"
    return ControlError(f"unit '{unit.name}': {what}; values must stay finite numbers "
                        "(lower the gain or the weights, or limit the output)")


class ControlUnit:
    """One PCT control unit; its inputs are wired by the :class:`~pct_core.control.hierarchy.Hierarchy`.

    The last computed values are kept as attributes (``reference``,
    ``perception``, ``error``, ``output``) so they can be traced.
    """

    __slots__ = ("name", "gain", "function", "reference", "perception", "error", "output")

    def __init__(self, name: str, gain: float, function: OutputFunction) -> None:
        self.name = name
        self.gain = gain
        self.function = function
        self.reset()

    def step(self, reference: float, perception: float) -> float:
        """Compare, amplify and output; returns the new output."""
        self.reference = reference
        self.perception = perception
        self.error = error = reference - perception
        drive = self.gain * error
        if drive - drive != 0.0:  # an infinity or NaN (inf - inf and nan - nan are nan)
            raise not_finite(self, drive)
        self.output = out = self.function(drive)
        if out - out != 0.0:
            raise not_finite(self, drive, out)
        return out

    def reset(self) -> None:
        self.function.reset()
        self.reference = self.perception = self.error = self.output = 0.0
