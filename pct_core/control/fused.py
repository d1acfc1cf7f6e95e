"""One control unit compiled into one closure: reference, perception, comparator, output.

:meth:`ControlUnit.step <pct_core.control.units.ControlUnit.step>` is the
definition of a unit's step; a hierarchy of 8-12 units calling it through its
reference and perception closures and its output function's ``__call__``
spends most of its time in those Python call layers, not in arithmetic.
:func:`fuse_unit` builds, once per unit, a closure ``step(signals)`` that does
the same work in one call, with the same operations in the same order, so its
numbers are bit for bit those of ``ControlUnit.step``:

* a constant reference is a number kept in the closure (no call);
* the built-in proportional and limit functions (``clip(gain * error)``) and the
  sign function with a fixed dead band are computed inline (the fast paths of
  :data:`_FAST_PATHS`, chosen by the function's exact class);
* every other output function, built-in or from a plugin, is called through its
  ``__call__`` bound once at build time (the general path).

The unit's ``reference``, ``perception``, ``error`` and ``output`` are written
onto the :class:`~pct_core.control.units.ControlUnit` every step, as before, so
tracing and everything else that reads them sees the same values.
"""

from __future__ import annotations

import math
import types
from collections.abc import Callable

from pct_core.control.units import ControlUnit, Limit, OutputFunction, Proportional, Sign

Signals = dict[str, float]
SignalFunction = Callable[[Signals], float]
UnitStep = Callable[[Signals], None]
"""A fused unit: one call per step computes and stores the unit's four values."""


def bound_call(function: OutputFunction) -> Callable[[float], float]:
    """``function``'s ``__call__`` bound once, so a step calls it without the lookup.

    ``function(drive)`` looks ``__call__`` up on the type at every call; for an
    instance of a class whose ``__call__`` is a Python function, the bound
    method is the same call without that lookup. Anything else (a plain
    function, a closure, a C callable) is returned as it is.
    """
    method = getattr(type(function), "__call__", None)
    if isinstance(function, (types.FunctionType, types.MethodType)) \
            or not isinstance(method, types.FunctionType):
        return function
    return types.MethodType(method, function)


def _fuse_clip(unit: ControlUnit, constant: float, reference: SignalFunction | None,
               perception: SignalFunction) -> UnitStep:
    """Proportional and limit: ``output = clip(gain * error, low, high)`` inline."""
    gain = unit.gain
    low, high = unit.function.low, unit.function.high  # type: ignore[attr-defined]
    if low == -math.inf and high == math.inf:  # no limit: the clip never changes the drive
        def step(s: Signals) -> None:
            unit.reference = r = constant if reference is None else reference(s)
            unit.perception = p = perception(s)
            unit.error = e = r - p
            unit.output = gain * e
        return step

    def step_clipped(s: Signals) -> None:
        unit.reference = r = constant if reference is None else reference(s)
        unit.perception = p = perception(s)
        unit.error = e = r - p
        d = gain * e
        unit.output = low if d < low else high if d > high else d
    return step_clipped


def _fuse_sign(unit: ControlUnit, constant: float, reference: SignalFunction | None,
               perception: SignalFunction) -> UnitStep:
    """Sign with a fixed dead band: ``+1 / -1 / 0`` of ``gain * error`` inline."""
    gain = unit.gain
    band = unit.function.dead_band  # type: ignore[attr-defined]
    minus_band = -band

    def step(s: Signals) -> None:
        unit.reference = r = constant if reference is None else reference(s)
        unit.perception = p = perception(s)
        unit.error = e = r - p
        d = gain * e
        unit.output = 1.0 if d > band else -1.0 if d < minus_band else 0.0
    return step


def _fuse_general(unit: ControlUnit, constant: float, reference: SignalFunction | None,
                  perception: SignalFunction) -> UnitStep:
    """Any output function: called once per step through its bound ``__call__``."""
    gain = unit.gain
    call = bound_call(unit.function)

    def step(s: Signals) -> None:
        unit.reference = r = constant if reference is None else reference(s)
        unit.perception = p = perception(s)
        unit.error = e = r - p
        unit.output = call(gain * e)
    return step


_FAST_PATHS: dict[type, Callable[[ControlUnit, float, SignalFunction | None, SignalFunction],
                                 UnitStep]] = {
    Proportional: _fuse_clip,
    Limit: _fuse_clip,
    Sign: _fuse_sign,
}
"""Output functions computed inline, by exact class (a subclass may change ``__call__``,
so it takes the general path). Each must give exactly what the class's ``__call__`` gives."""


def fuse_unit(unit: ControlUnit, reference: SignalFunction | float,
              perception: SignalFunction) -> UnitStep:
    """``unit``'s step as one closure: ``unit.step(reference(s), perception(s))``, fused.

    ``reference`` is the unit's reference function, or a number for a constant
    reference. The closure writes the same four values on ``unit`` as
    :meth:`ControlUnit.step` and advances the output function's state the same way.
    """
    if callable(reference):
        constant, read = 0.0, reference
    else:
        constant, read = float(reference), None
    fuse = _FAST_PATHS.get(type(unit.function), _fuse_general)
    return fuse(unit, constant, read, perception)
