"""The control hierarchy: units wired by their references, stepped once per frame.

Step order, every environment step:

1. **perceive**: the perception plugin turns the frame into signals; the core
   adds ``press_rate`` (the actuator's presses so far) and, for an actuator
   with ``axes``, ``press_rate_<axis>`` for each axis;
2. **top-down control**: units in level order (every unit after the unit that
   sets its reference): read the reference (constant, signal, or the output
   the unit above produced *this* step), compute the input function, then
   error = reference - perception and output = f(gain * error);
3. **act**: the actuator turns the output of each axis's input unit into one
   combined action.

The spec is compiled once into a flat plan of small closures, so the per-step
work is a handful of float operations per unit. Every unit's last reference,
perception, error and output stay readable on the :class:`ControlUnit`
objects for tracing.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from operator import itemgetter

from pct_core.control.actuator import Actuator
from pct_core.control.units import (
    ControlUnit,
    Integrator,
    LeakyIntegrator,
    Limit,
    OutputFunction,
    Proportional,
    Sign,
)
from pct_core.spec.check import CheckedSpec, axis_press_rate_signals
from pct_core.spec.model import OutputSpec, PerceptionInput, ReferenceInput

Signals = dict[str, float]
SignalFunction = Callable[[Signals], float]


def make_output_function(spec: OutputSpec) -> OutputFunction:
    """Build the output function a spec names."""
    low, high = spec.limit if spec.limit is not None else (-math.inf, math.inf)
    if spec.function == "proportional":
        return Proportional(low, high)
    if spec.function == "limit":
        return Limit(low, high)
    if spec.function == "integrator":
        return Integrator(low, high)
    if spec.function == "leaky_integrator":
        assert spec.slow is not None  # guaranteed by OutputSpec validation
        return LeakyIntegrator(spec.slow, low, high)
    if spec.function == "sign":
        return Sign(spec.dead_band)
    raise ValueError(f"unknown output function {spec.function!r}")


def make_input_function(spec: PerceptionInput) -> SignalFunction:
    """``transform(sum(weight * signal) + bias)`` as a closure over the signal dict."""
    terms = list(spec.signals.items())
    bias = spec.bias
    if len(terms) == 1 and terms[0][1] == 1.0 and bias == 0.0:
        linear: SignalFunction = itemgetter(terms[0][0])
    elif len(terms) == 1:
        (name, weight), = terms
        def linear(s: Signals) -> float:
            return weight * s[name] + bias
    elif len(terms) == 2:
        (name_a, weight_a), (name_b, weight_b) = terms
        def linear(s: Signals) -> float:
            return weight_a * s[name_a] + weight_b * s[name_b] + bias
    else:
        def linear(s: Signals) -> float:
            return sum(w * s[n] for n, w in terms) + bias
    if spec.transform == "abs":
        return lambda s: abs(linear(s))
    if spec.transform == "sign":
        return lambda s: float((v := linear(s)) > 0) - float(v < 0)
    return linear


def make_reference_function(spec: ReferenceInput, units: dict[str, ControlUnit]) -> SignalFunction:
    """The reference source as a closure: constant, signal, or another unit's output."""
    scale, offset = spec.scale, spec.offset
    if spec.value is not None:
        constant = spec.value * scale + offset
        return lambda s: constant
    if spec.signal is not None:
        name = spec.signal
        if scale == 1.0 and offset == 0.0:
            return itemgetter(name)
        return lambda s: s[name] * scale + offset
    source = units[spec.unit]  # type: ignore[index]
    if scale == 1.0 and offset == 0.0:
        return lambda s: source.output
    return lambda s: source.output * scale + offset


class Hierarchy:
    """A compiled PCT hierarchy plus its actuator: ``step(signals) -> action``."""

    def __init__(self, checked: CheckedSpec) -> None:
        spec = checked.spec
        self.levels = dict(checked.levels)
        self.units: dict[str, ControlUnit] = {
            name: ControlUnit(name, unit.gain, make_output_function(unit.output))
            for name, unit in spec.units.items()
        }
        self.order = checked.order
        self._plan: list[tuple[Callable[[float, float], float], SignalFunction, SignalFunction]] = [
            (self.units[name].step,
             make_reference_function(spec.units[name].reference, self.units),
             make_input_function(spec.units[name].perception))
            for name in self.order
        ]
        launch = spec.actuator.launch
        provider = checked.provider
        last_unit = list(spec.units)[-1]
        self.actuator = Actuator(
            spec.actuator, checked.env_info.action_meanings,
            launch_action=launch.action or provider.launch_action,
            launch_signal=launch.when or provider.launch_signal,
            default_input=last_unit,
        )
        axis_specs = spec.actuator.axis_specs(last_unit)
        self.drive_units = tuple(self.units[axis.input] for axis in axis_specs.values())
        """The unit driving each axis of the actuator, in axis order."""
        self.input_unit = self.drive_units[0]
        self._one_axis = len(self.drive_units) == 1
        self._axis_signals = tuple((name, axis) for name, axis in
                                   zip(axis_press_rate_signals(spec.actuator), self.actuator.axes))

    def reset(self) -> None:
        """Forget all state (integrators, press counts) before a new episode."""
        for unit in self.units.values():
            unit.reset()
        self.actuator.reset()

    def step(self, signals: Signals) -> int:
        """Run one control step on this frame's signals; return the action index."""
        actuator = self.actuator
        signals["press_rate"] = actuator.press_rate
        for name, axis in self._axis_signals:
            signals[name] = axis.press_rate
        for step, reference, perception in self._plan:
            step(reference(signals), perception(signals))
        if self._one_axis:
            return actuator.act_one(self.input_unit.output, signals)
        return actuator.act([unit.output for unit in self.drive_units], signals)
