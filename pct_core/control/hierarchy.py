"""The control hierarchy: units wired by their references, stepped once per frame.

Step order, every environment step:

1. **perceive**: the perception plugin turns the frame into signals; the core
   adds ``press_rate`` (the actuator's presses so far), ``episode_step`` (the
   steps since the episode began) and, for an actuator with ``axes``,
   ``press_rate_<axis>`` for each axis;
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

The spec is compiled once into a flat plan: each unit one closure
(:func:`~pct_core.control.fused.fuse_unit`) that reads its reference and
perception (:mod:`pct_core.control.readers`), compares and computes its output
in one call, the built-in ``proportional``, ``limit`` and ``sign`` inline and
any other output function through its ``__call__``; the output functions'
getters read constants and units' outputs directly. So the per-step work is a
handful of float operations and about one call per unit, plus one per output
function that is not inline. Every unit's last reference, perception, error
and output stay readable on the :class:`ControlUnit` objects for tracing.
"""

from __future__ import annotations

import zlib

import numpy as np

from pct_core.control.actuator import Actuator
from pct_core.control.functions import Getter
from pct_core.control.fused import UnitStep, fuse_unit
from pct_core.control.readers import (
    SignalFunction,
    compiled_input,
    compiled_reference,
    constant_reference,
    make_input_function,
    make_reference_function,
    perception_of,
)
from pct_core.control.units import ControlUnit
from pct_core.spec.check import CheckedSpec, axis_press_rate_signals
from pct_core.spec.model import ReferenceInput

Signals = dict[str, float]


class _Step:
    """What output functions may read during a step: its signals and the episode's seed."""

    __slots__ = ("signals", "seed")

    def __init__(self) -> None:
        self.signals: Signals = {}
        self.seed = 0


def _source_getter(reference: ReferenceInput, units: dict[str, ControlUnit], step: _Step
                   ) -> Getter:
    """A getter of a reference-like source this step: what ``make_reference_function`` reads.

    A constant, one unit's output or one signal is read directly (one call per
    read); a sum reads this step's signals through ``step``.
    """
    constant = constant_reference(reference)
    if constant is not None:
        return lambda: constant
    scale, offset = reference.scale, reference.offset
    if reference.unit is not None:
        source = units[reference.unit]
        if scale == 1.0 and offset == 0.0:
            return lambda: source.output
        return lambda: source.output * scale + offset
    if reference.signal is not None:
        name = reference.signal
        if scale == 1.0 and offset == 0.0:
            return lambda: step.signals[name]
        return lambda: step.signals[name] * scale + offset
    read = make_reference_function(reference, units)
    return lambda: read(step.signals)


class _Context:
    """The :class:`~pct_core.control.functions.FunctionContext` of one unit."""

    def __init__(self, unit: str, units: dict[str, ControlUnit], step: _Step) -> None:
        self.unit, self._units, self._step = unit, units, step

    def signal(self, name: str) -> Getter:
        step = self._step
        return lambda: step.signals[name]

    def source(self, reference: ReferenceInput) -> Getter:
        return _source_getter(reference, self._units, self._step)

    def rng(self) -> np.random.Generator:
        return np.random.default_rng([self._step.seed, zlib.crc32(self.unit.encode())])


class Hierarchy:
    """A compiled PCT hierarchy plus its actuator: ``step(signals) -> action``."""

    def __init__(self, checked: CheckedSpec) -> None:
        spec = checked.spec
        self.levels = dict(checked.levels)
        self._step = _Step()
        self._episode_step = 0
        """Steps since the last :meth:`reset`: the ``episode_step`` signal."""
        built: dict[str, ControlUnit] = {}
        for name in checked.order:  # sources first: a factory may ask for their getters
            entry, params = checked.outputs[name]
            function = entry.factory(params, _Context(name, built, self._step))
            built[name] = ControlUnit(name, spec.units[name].gain, function)
        self.units: dict[str, ControlUnit] = {name: built[name] for name in spec.units}
        self.order = checked.order
        self.perception_order = checked.perception_order or self.order
        perceives_units = any(u.perception.units for u in spec.units.values())
        perceptions = {name: compiled_input(spec.units[name].perception, self.units)
                       for name in spec.units}
        references = {name: compiled_reference(spec.units[name].reference, self.units)
                      for name in spec.units}
        self._perceive: list[tuple[ControlUnit, SignalFunction]] = []
        if perceives_units:  # two passes: perceptions bottom-up, then control top-down
            self._perceive = [(self.units[n], make_input_function(spec.units[n].perception,
                                                                  self.units))
                              for n in self.perception_order]
            perceptions = {n: perception_of(self.units[n]) for n in self.order}
        # else one fused pass (see the module docstring)
        self._plan: list[UnitStep] = [fuse_unit(self.units[n], references[n], perceptions[n])
                                      for n in self.order]
        """Every unit's step (:func:`~pct_core.control.fused.fuse_unit`), in control order."""
        launch = spec.actuator.launch
        provider = checked.provider
        last_unit = list(spec.units)[-1]
        self.actuator = Actuator(
            spec.actuator, checked.env_info.action_meanings,
            launch_action=launch.action or provider.launch_action,
            launch_signal=launch.when or provider.launch_signal,
            default_input=last_unit, units=self.units,
        )
        self._first_axis = self.actuator.axes[0]
        axis_specs = spec.actuator.axis_specs(last_unit)
        self.drive_units = tuple(self.units[axis.input] for axis in axis_specs.values())
        """The unit driving each axis of the actuator, in axis order."""
        self.input_unit = self.drive_units[0]
        self._one_axis = len(self.drive_units) == 1
        self._axis_signals = tuple((name, axis) for name, axis in
                                   zip(axis_press_rate_signals(spec.actuator), self.actuator.axes))
        if not self._perceive and self._one_axis and not self._axis_signals:
            self.step = self._step_one_pass  # type: ignore[method-assign]

    def reset(self, seed: int | None = None) -> None:
        """Forget all state (integrators, press counts) before a new episode.

        ``seed`` is the episode's seed; output functions that draw random
        numbers (``ecoli``) seed from it, so an episode replays exactly.
        """
        self._step.seed = seed if seed is not None else 0
        self._episode_step = 0
        for unit in self.units.values():
            unit.reset()
        self.actuator.reset()

    def step(self, signals: Signals) -> int:
        """Run one control step on this frame's signals; return the action index."""
        actuator = self.actuator
        signals["press_rate"] = self._first_axis.press_rate
        signals["episode_step"] = float(self._episode_step)
        self._episode_step += 1
        for name, axis in self._axis_signals:
            signals[name] = axis.press_rate
        self._step.signals = signals
        for unit, perception in self._perceive:
            unit.perception = perception(signals)
        for step in self._plan:
            step(signals)
        if self._one_axis:
            return actuator.act_one(self.input_unit.output, signals)
        return actuator.act([unit.output for unit in self.drive_units], signals)

    def _step_one_pass(self, signals: Signals) -> int:
        """:meth:`step` for one axis when no input function reads a unit: one pass over
        the fused units and the actuator, nothing else."""
        signals["press_rate"] = self._first_axis.press_rate
        signals["episode_step"] = float(self._episode_step)
        self._episode_step += 1
        self._step.signals = signals
        for step in self._plan:
            step(signals)
        return self.actuator.act_one(self.input_unit.output, signals)
