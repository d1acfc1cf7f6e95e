"""The control hierarchy: units wired by their references, stepped once per frame.

Step order, every environment step:

1. **perceive**: the perception plugin turns the frame into signals; the core
   adds ``press_rate`` (the actuator's presses so far) and, for an actuator
   with ``axes``, ``press_rate_<axis>`` for each axis;
2. **perceptions, bottom-up**: every unit's input function, each after the
   units whose perceptions it reads (``perception: {units: ...}``);
3. **control, top-down**: units in level order (every unit after the units
   whose outputs it reads): read the reference (constants, signals, and the
   outputs the units above produced *this* step), then error = reference -
   perception and output = f(gain * error);
4. **act**: the actuator turns the output of each axis's input unit into one
   combined action.

When no input function reads another unit (every shipped hierarchy), steps 2
and 3 are fused into one pass in control order, each unit computing its
perception just before its comparator; as perceptions then read only signals,
the numbers are the same as the two passes would give.

The spec is compiled once into a flat plan of small closures, so the per-step
work is a handful of float operations per unit. Every unit's last reference,
perception, error and output stay readable on the :class:`ControlUnit`
objects for tracing.
"""

from __future__ import annotations

import zlib
from collections.abc import Callable
from operator import itemgetter

import numpy as np

from pct_core.control.actuator import Actuator
from pct_core.control.functions import TRANSFORMS, Getter
from pct_core.control.units import ControlUnit
from pct_core.spec.check import CheckedSpec, axis_press_rate_signals
from pct_core.spec.model import PerceptionInput, ReferenceInput

Signals = dict[str, float]
SignalFunction = Callable[[Signals], float]


def _weighted_sum(terms: list[tuple[Callable[[Signals], float], float]], bias: float
                  ) -> SignalFunction:
    """``sum(weight * term(s)) + bias``, unrolled for one and two terms."""
    if len(terms) == 1:
        (term, weight), = terms
        return lambda s: weight * term(s) + bias
    if len(terms) == 2:
        (term_a, weight_a), (term_b, weight_b) = terms
        return lambda s: weight_a * term_a(s) + weight_b * term_b(s) + bias
    return lambda s: sum(w * term(s) for term, w in terms) + bias


def make_input_function(spec: PerceptionInput, units: dict[str, ControlUnit] | None = None
                        ) -> SignalFunction:
    """``transform(sum(weight * signal) + sum(weight * perception) + bias)`` as a closure.

    Other units' perceptions are read from ``units`` (their ``perception`` of this step).
    """
    terms = list(spec.signals.items())
    bias = spec.bias
    if spec.units:
        assert units is not None, "an input function that reads units needs the units"
        linear = _weighted_sum(
            [(itemgetter(n), w) for n, w in terms]
            + [(_perception_of(units[n]), w) for n, w in spec.units.items()], bias)
    elif len(terms) == 1 and terms[0][1] == 1.0 and bias == 0.0:
        linear = itemgetter(terms[0][0])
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
    transform = TRANSFORMS[spec.transform][1]
    if transform is None:
        return linear
    return lambda s: transform(linear(s))


def _perception_of(unit: ControlUnit) -> SignalFunction:
    return lambda s: unit.perception


def _output_of(unit: ControlUnit) -> SignalFunction:
    return lambda s: unit.output


def make_reference_function(spec: ReferenceInput, units: dict[str, ControlUnit]) -> SignalFunction:
    """The reference as a closure: a constant, a signal, another unit's output, or a sum of them."""
    scale, offset = spec.scale, spec.offset
    if spec.is_sum:
        terms = ([(_output_of(units[n]), w) for n, w in spec.units.items()]
                 + [(itemgetter(n), w) for n, w in spec.signals.items()])
        total = _weighted_sum(terms, spec.value or 0.0)
        if scale == 1.0 and offset == 0.0:
            return total
        return lambda s: total(s) * scale + offset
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


class _Step:
    """What output functions may read during a step: its signals and the episode's seed."""

    __slots__ = ("signals", "seed", "used")
    # ``used``: some output function reads signals or sources, so ``step`` must store them

    def __init__(self) -> None:
        self.signals: Signals = {}
        self.seed = 0
        self.used = False


class _Context:
    """The :class:`~pct_core.control.functions.FunctionContext` of one unit."""

    def __init__(self, unit: str, units: dict[str, ControlUnit], step: _Step) -> None:
        self.unit, self._units, self._step = unit, units, step

    def signal(self, name: str) -> Getter:
        step = self._step
        step.used = True
        return lambda: step.signals[name]

    def source(self, reference: ReferenceInput) -> Getter:
        step = self._step
        step.used = True
        read = make_reference_function(reference, self._units)
        return lambda: read(step.signals)

    def rng(self) -> np.random.Generator:
        return np.random.default_rng([self._step.seed, zlib.crc32(self.unit.encode())])


class Hierarchy:
    """A compiled PCT hierarchy plus its actuator: ``step(signals) -> action``."""

    def __init__(self, checked: CheckedSpec) -> None:
        spec = checked.spec
        self.levels = dict(checked.levels)
        self._step = _Step()
        built: dict[str, ControlUnit] = {}
        for name in checked.order:  # sources first: a factory may ask for their getters
            entry, params = checked.outputs[name]
            function = entry.factory(params, _Context(name, built, self._step))
            built[name] = ControlUnit(name, spec.units[name].gain, function)
        self.units: dict[str, ControlUnit] = {name: built[name] for name in spec.units}
        self.order = checked.order
        self.perception_order = checked.perception_order or self.order
        perceives_units = any(u.perception.units for u in spec.units.values())
        perceptions = {name: make_input_function(spec.units[name].perception, self.units)
                       for name in spec.units}
        references = {name: make_reference_function(spec.units[name].reference, self.units)
                      for name in spec.units}
        self._plan: list[tuple[Callable[[float, float], float], SignalFunction, SignalFunction]]
        self._perceive: list[tuple[ControlUnit, SignalFunction]] = []
        if perceives_units:  # two passes: perceptions bottom-up, then control top-down
            self._perceive = [(self.units[n], perceptions[n]) for n in self.perception_order]
            self._plan = [(self.units[n].step, references[n], _perception_of(self.units[n]))
                          for n in self.order]
        else:  # one fused pass (see the module docstring)
            self._plan = [(self.units[n].step, references[n], perceptions[n]) for n in self.order]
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
        if not self._perceive and not self._step.used and self._one_axis and not self._axis_signals:
            self.step = self._step_fused  # type: ignore[method-assign]

    def reset(self, seed: int | None = None) -> None:
        """Forget all state (integrators, press counts) before a new episode.

        ``seed`` is the episode's seed; output functions that draw random
        numbers (``ecoli``) seed from it, so an episode replays exactly.
        """
        self._step.seed = seed if seed is not None else 0
        for unit in self.units.values():
            unit.reset()
        self.actuator.reset()

    def step(self, signals: Signals) -> int:
        """Run one control step on this frame's signals; return the action index."""
        actuator = self.actuator
        signals["press_rate"] = actuator.press_rate
        for name, axis in self._axis_signals:
            signals[name] = axis.press_rate
        self._step.signals = signals
        for unit, perception in self._perceive:
            unit.perception = perception(signals)
        for step, reference, perception in self._plan:
            step(reference(signals), perception(signals))
        if self._one_axis:
            return actuator.act_one(self.input_unit.output, signals)
        return actuator.act([unit.output for unit in self.drive_units], signals)

    def _step_fused(self, signals: Signals) -> int:
        """:meth:`step` for one axis when no input function reads a unit and no output
        function reads signals: one pass and nothing else, the per-step cost of a plain tree."""
        actuator = self.actuator
        signals["press_rate"] = actuator.press_rate
        for step, reference, perception in self._plan:
            step(reference(signals), perception(signals))
        return actuator.act_one(self.input_unit.output, signals)
