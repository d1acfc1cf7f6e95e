"""One control unit compiled into one call per step: reference, perception, comparator, output.

:meth:`ControlUnit.step <pct_core.control.units.ControlUnit.step>` is the
definition of a unit's step. A hierarchy of 8-12 units stepping it through a
reference closure, a perception closure and the output function's ``__call__``
spends most of its time in those Python call layers (each one costlier still
in a real run, where the emulator and the perceiver leave the caches cold
between control steps), not in arithmetic. :func:`fuse_unit` builds, once per
unit, a closure ``step(signals)`` that does the same work with as few calls as
it can, computing the same operations in the same order, so its numbers are
bit for bit those of ``ControlUnit.step``:

* the common shapes of a reference (a constant; one unit's output) and of an
  input function (one signal, weight 1, no bias or transform) are read inline;
  any other shape calls its reader (:mod:`pct_core.control.readers`);
* the built-in ``proportional`` and ``limit`` (``clip(gain * error, low, high)``)
  and ``sign`` with a fixed dead band are computed inline, chosen by the output
  function's exact class (a subclass may change ``__call__``);
* every other output function, built-in or from a plugin, is called through its
  ``__call__`` bound once at build time (the general path).

Every unit's closure is the same code body, its choices made from values bound
when the unit is built, so a step runs one small piece of code whatever the
mix of units. The unit's ``reference``, ``perception``, ``error``
and ``output`` are written onto the :class:`~pct_core.control.units.ControlUnit`
every step, as before, so tracing (and anything else reading them) sees the
same values.
"""

from __future__ import annotations

import inspect
import math
import types
from collections.abc import Callable

from pct_core.control.units import (
    ControlUnit,
    Limit,
    OutputFunction,
    Proportional,
    Sign,
    not_finite,
)

Signals = dict[str, float]
SignalFunction = Callable[[Signals], float]

_CLIPPED = (Proportional, Limit)
"""Output functions whose ``__call__`` is ``clip(drive, low, high)``, computed inline."""


def bound_call(function: OutputFunction) -> Callable[[float], float]:
    """``function``'s ``__call__`` bound once, so a step calls it without the lookup.

    ``function(drive)`` looks ``__call__`` up on the type at every call; for an
    instance of a class whose ``__call__`` is a Python function, the bound
    method is the same call without that lookup. Anything else (a plain
    function, a closure, a C callable) is returned as it is.
    """
    method = inspect.getattr_static(type(function), "__call__", None)
    if isinstance(function, (types.FunctionType, types.MethodType)) \
            or not isinstance(method, types.FunctionType):  # e.g. a staticmethod: as it is
        return function
    return types.MethodType(method, function)


UnitStep = Callable[[Signals], None]
"""A fused unit: one call per step computes and stores the unit's four values."""


def fuse_unit(unit: ControlUnit, reference: SignalFunction | float | ControlUnit,
              perception: SignalFunction | str | int) -> UnitStep:
    """``unit``'s step as one call: ``unit.step(reference(s), perception(s))``, fused.

    ``reference`` is the unit's reference function, a number (a constant
    reference) or a :class:`ControlUnit` (whose output this step is the
    reference); ``perception`` is its input function, or a signal name (the
    input function that reads that one signal as it is; with signals read by
    position, the signal's position, an ``int``). The closure writes
    the same four values on ``unit`` as :meth:`ControlUnit.step` and advances
    the output function's state the same way.
    """
    source = reference if isinstance(reference, ControlUnit) else None
    read = reference if source is None and callable(reference) else None
    constant = 0.0 if source is not None or read is not None else float(reference)  # type: ignore[arg-type]
    name = perception if isinstance(perception, (str, int)) else None
    gain = unit.gain
    function = unit.function
    call: Callable[[float], float] | None = None
    sign, low, high = False, -math.inf, math.inf
    if type(function) in _CLIPPED:
        low, high = function.low, function.high  # type: ignore[attr-defined]
    elif type(function) is Sign:
        sign, high = True, function.dead_band  # type: ignore[attr-defined]
        low = -high  # Sign compares with -dead_band: the same number
    else:
        call = bound_call(function)

    def step(s: Signals) -> None:
        """The unit's step: the same code for every unit, its choices made above."""
        if source is not None:
            r = source.output
        elif read is None:
            r = constant
        else:
            r = read(s)
        p = s[name] if name is not None else perception(s)  # type: ignore[index, operator]
        unit.reference = r
        unit.perception = p
        unit.error = e = r - p
        d = gain * e
        if d - d != 0.0:  # an infinity or NaN: inf - inf and nan - nan are nan
            raise not_finite(unit, d)
        if call is not None:
            unit.output = o = call(d)
            if o - o != 0.0:
                raise not_finite(unit, d, o)
        elif sign:  # Sign: +1 above the dead band (high), -1 below -dead_band (low), else 0
            unit.output = 1.0 if d > high else -1.0 if d < low else 0.0
        else:  # clip(drive, low, high); no limit is low -inf, high +inf: the drive itself
            unit.output = low if d < low else high if d > high else d
    return step
