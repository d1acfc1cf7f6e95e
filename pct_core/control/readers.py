"""A unit's input function and reference, compiled into closures of this step's signals.

:func:`make_input_function` and :func:`make_reference_function` turn the YAML's
``perception:`` and ``reference:`` into ``f(signals) -> float``. They are
called once per unit when a hierarchy is built; the closures are what runs
every step, so each common shape gets its own closure that reads its signals
(``s[name]``) and the units' values (``unit.output``) directly, with no further
call. A signal is read as ``s[key]``: ``key`` is its name (``s`` a dict), or, for a
hierarchy built with a signal order, its position (``s`` a list; see ``keys``).
Every shape computes the same operations in the same order:

* one term: ``weight * x + bias``; two terms: ``weight_a * a + weight_b * b + bias``;
* three or more: ``0.0 + w1 * x1 + w2 * x2 + ...`` left to right, then ``+ bias``
  (what ``sum()`` of the terms gave on Python 3.11; written out so that the
  result does not depend on the Python version, whose ``sum()`` of floats
  compensates rounding from 3.12 on);
* a reference's terms are its units' outputs, then its signals; an input
  function's, its signals, then its units' perceptions;
* ``scale`` and ``offset`` apply last: ``x * scale + offset``, skipped when they
  are 1 and 0.
"""

from __future__ import annotations

from collections.abc import Callable, Hashable, Mapping
from operator import itemgetter

from pct_core.control.functions import TRANSFORMS
from pct_core.control.units import ControlUnit
from pct_core.spec.model import PerceptionInput, ReferenceInput

Signals = dict[str, float]
SignalFunction = Callable[[Signals], float]
SignalKeys = Mapping[str, int] | None
"""Where each signal is in this step's signals: ``None`` reads them by name (a dict, the
default); a mapping ``name -> position`` reads them by position (a list whose layout the
hierarchy fixed when it was built: see :class:`~pct_core.control.hierarchy.Hierarchy`)."""


def key_of(keys: SignalKeys, name: str) -> Hashable:
    """What ``signals[...]`` takes for signal ``name``: the name, or its position in ``keys``."""
    return name if keys is None else keys[name]


def _term_sum(terms: list[tuple[Callable[[Signals], float], float]], bias: float
              ) -> SignalFunction:
    """``sum(weight * term(s)) + bias`` for terms that are callables (the rare shapes)."""
    if len(terms) == 1:
        (term, weight), = terms
        return lambda s: weight * term(s) + bias
    if len(terms) == 2:
        (term_a, weight_a), (term_b, weight_b) = terms
        return lambda s: weight_a * term_a(s) + weight_b * term_b(s) + bias

    def total(s: Signals) -> float:
        value = 0.0
        for term, weight in terms:
            value += weight * term(s)
        return value + bias
    return total


def _signal_sum(terms: list[tuple[str, float]], bias: float) -> SignalFunction:
    """``sum(weight * s[name]) + bias``, reading the signals directly."""
    if len(terms) == 1:
        (name, weight), = terms
        return lambda s: weight * s[name] + bias
    if len(terms) == 2:
        (name_a, weight_a), (name_b, weight_b) = terms
        return lambda s: weight_a * s[name_a] + weight_b * s[name_b] + bias

    def total(s: Signals) -> float:
        value = 0.0
        for name, weight in terms:
            value += weight * s[name]
        return value + bias
    return total


def _output_sum(units: list[tuple[ControlUnit, float]], signals: list[tuple[str, float]],
                bias: float) -> SignalFunction:
    """``sum(weight * unit.output) + sum(weight * s[name]) + bias``, reading both directly."""
    if not units:
        return _signal_sum(signals, bias)
    if len(units) + len(signals) == 1:
        (unit, weight), = units
        return lambda s: weight * unit.output + bias
    if len(units) + len(signals) == 2:
        if len(units) == 2:
            (unit_a, weight_a), (unit_b, weight_b) = units
            return lambda s: weight_a * unit_a.output + weight_b * unit_b.output + bias
        (unit, weight_a), = units
        (name, weight_b), = signals
        return lambda s: weight_a * unit.output + weight_b * s[name] + bias
    if len(units) + len(signals) == 3 and len(units) >= 2:  # e.g. breakout's position
        if len(units) == 3:
            (unit_a, weight_a), (unit_b, weight_b), (unit_c, weight_c) = units
            return lambda s: (0.0 + weight_a * unit_a.output + weight_b * unit_b.output
                              + weight_c * unit_c.output + bias)
        (unit_a, weight_a), (unit_b, weight_b) = units
        (name, weight_c), = signals
        return lambda s: (0.0 + weight_a * unit_a.output + weight_b * unit_b.output
                          + weight_c * s[name] + bias)

    def total(s: Signals) -> float:
        value = 0.0
        for unit, weight in units:
            value += weight * unit.output
        for name, weight in signals:
            value += weight * s[name]
        return value + bias
    return total


def perception_of(unit: ControlUnit) -> SignalFunction:
    """A reader of ``unit``'s perception of this step (set before it is read)."""
    return lambda s: unit.perception


def make_input_function(spec: PerceptionInput, units: dict[str, ControlUnit] | None = None,
                        keys: SignalKeys = None) -> SignalFunction:
    """``transform(sum(weight * signal) + sum(weight * perception) + bias)`` as a closure.

    Other units' perceptions are read from ``units`` (their ``perception`` of this step);
    signals by name, or with ``keys`` by position.
    """
    terms = [(key_of(keys, n), w) for n, w in spec.signals.items()]
    bias = spec.bias
    transform = TRANSFORMS[spec.transform][1]
    linear: SignalFunction
    if spec.units:
        assert units is not None, "an input function that reads units needs the units"
        linear = _term_sum([(itemgetter(n), w) for n, w in terms]
                           + [(perception_of(units[n]), w) for n, w in spec.units.items()],
                           bias)
    elif not terms:  # a constant perception: the empty sum plus the bias, transformed
        constant = 0.0 + bias
        if transform is not None:
            constant = transform(constant)
        return lambda s: constant
    elif len(terms) == 1 and terms[0][1] == 1.0 and bias == 0.0:
        linear = itemgetter(terms[0][0])
    else:
        linear = _signal_sum(terms, bias)
    if transform is None:
        return linear
    return lambda s: transform(linear(s))


def constant_reference(spec: ReferenceInput) -> float | None:
    """The number a constant reference always is (``value * scale + offset``), else ``None``."""
    if spec.is_sum or spec.value is None:
        return None
    return spec.value * spec.scale + spec.offset


def make_reference_function(spec: ReferenceInput, units: dict[str, ControlUnit],
                            keys: SignalKeys = None) -> SignalFunction:
    """The reference as a closure: a constant, a signal, another unit's output, or a sum of them
    (signals read by name, or with ``keys`` by position)."""
    scale, offset = spec.scale, spec.offset
    if spec.is_sum:
        total = _output_sum([(units[n], w) for n, w in spec.units.items()],
                            [(key_of(keys, n), w) for n, w in spec.signals.items()],
                            spec.value or 0.0)
        if scale == 1.0 and offset == 0.0:
            return total
        return lambda s: total(s) * scale + offset
    constant = constant_reference(spec)
    if constant is not None:
        return lambda s: constant
    if spec.signal is not None:
        name = key_of(keys, spec.signal)
        if scale == 1.0 and offset == 0.0:
            return itemgetter(name)
        return lambda s: s[name] * scale + offset
    source = units[spec.unit]  # type: ignore[index]
    if scale == 1.0 and offset == 0.0:
        return lambda s: source.output
    return lambda s: source.output * scale + offset


def single_signal(spec: PerceptionInput) -> str | None:
    """The one signal an input function reads as it is (weight 1, no bias or transform), or None."""
    if spec.units or spec.transform != "none" or spec.bias != 0.0 or len(spec.signals) != 1:
        return None
    (name, weight), = spec.signals.items()
    return name if weight == 1.0 else None


def compiled_input(spec: PerceptionInput, units: dict[str, ControlUnit], keys: SignalKeys = None
                   ) -> SignalFunction | str | int:
    """An input function as :func:`~pct_core.control.fused.fuse_unit` takes it: the name (with
    ``keys``, the position) of the one signal it reads as it is, or its closure."""
    name = single_signal(spec)
    return key_of(keys, name) if name is not None else make_input_function(spec, units, keys)  # type: ignore[return-value]


def compiled_reference(spec: ReferenceInput, units: dict[str, ControlUnit],
                       keys: SignalKeys = None) -> SignalFunction | float | ControlUnit:
    """A reference as :func:`~pct_core.control.fused.fuse_unit` takes it: the number of a
    constant, the unit whose output it is as it is, or its closure."""
    constant = constant_reference(spec)
    if constant is not None:
        return constant
    if spec.unit is not None and spec.scale == 1.0 and spec.offset == 0.0:
        return units[spec.unit]
    return make_reference_function(spec, units, keys)
