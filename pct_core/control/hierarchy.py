"""The control hierarchy: units wired by their references, stepped once per frame.

Step order, every environment step:

1. **perceive**: the perception plugin turns the frame into signals; the core
   adds ``press_rate`` (the actuator's presses so far), ``episode_step`` (the
   steps since the episode began), ``episode_frame`` (the same in emulator
   frames: steps times the frameskip) and, for an actuator with ``axes``,
   ``press_rate_<axis>`` for each axis;
2. **perceptions, bottom-up**: every unit's input function, each after the
   units whose perceptions it reads (``perception: {units: ...}``);
3. **control, top-down**: units in level order (every unit after the units
   whose outputs it reads): read the reference (constants, signals, and the
   outputs the units above produced *this* step), then error = reference -
   perception and output = f(gain * error);
4. **act**: the actuator turns the output of each axis's input unit into one
   combined action.

The signals come as a dict, or by position: with a perceiver that hands its
values back in a fixed order (:class:`~pct_core.api.PositionalPerceiver`) the
hierarchy is built with that ``signal_order`` and every reader indexes one list
(the perceiver's values, then the core signals) instead of looking names up;
the numbers are the same (:meth:`Hierarchy.step_values`).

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

import math
import zlib
from collections.abc import Mapping, Sequence
from typing import Protocol

import numpy as np

from pct_core.control.actuator import Actuator
from pct_core.control.functions import FunctionParams, Getter, OutputFunctionEntry
from pct_core.control.fused import UnitStep, fuse_unit
from pct_core.control.readers import (
    SignalFunction,
    SignalKeys,
    compiled_input,
    compiled_reference,
    constant_reference,
    make_input_function,
    make_reference_function,
    perception_of,
)
from pct_core.control.signals import CORE_SIGNALS, axis_press_rate_signals
from pct_core.control.units import ControlUnit
from pct_core.spec.model import HierarchySpec, PerceptionInput, ReferenceInput


class _EnvFacts(Protocol):
    @property
    def frameskip(self) -> int: ...
    @property
    def action_meanings(self) -> tuple[str, ...]: ...


class _Launcher(Protocol):
    @property
    def launch_action(self) -> str | None: ...
    @property
    def launch_signal(self) -> str | None: ...


class HierarchySource(Protocol):
    """What a :class:`Hierarchy` is built from, as this layer sees it: the spec and what its
    checks resolved (control order, levels, each unit's output function and parameters, the
    environment's frameskip and actions, the perceiver's launch). A checked spec
    (:class:`pct_core.binding.check.CheckedSpec`, made in the binding layer above this one) is
    one; the control layer names only what it reads."""

    @property
    def spec(self) -> HierarchySpec: ...
    @property
    def levels(self) -> Mapping[str, int]: ...
    @property
    def order(self) -> tuple[str, ...]: ...
    @property
    def perception_order(self) -> tuple[str, ...]: ...
    @property
    def outputs(self) -> Mapping[str, tuple[OutputFunctionEntry, FunctionParams]]: ...
    @property
    def env_info(self) -> _EnvFacts: ...
    @property
    def provider(self) -> _Launcher: ...

Signals = dict[str, float]


def _limits_of(unit: ControlUnit) -> tuple[float, float]:
    """The ``(low, high)`` output limit of ``unit``; TypeError for a function without one."""
    low = getattr(unit.function, "low", None)
    high = getattr(unit.function, "high", None)
    if not isinstance(low, (int, float)) or not isinstance(high, (int, float)) \
            or not math.isfinite(low) or not math.isfinite(high):
        raise TypeError(f"unit {unit.name!r}: its output function has no finite limit")
    return low, high


class _Step:
    """What output functions may read during a step: its signals and the episode's seed."""

    __slots__ = ("signals", "seed")

    def __init__(self) -> None:
        self.signals: Signals = {}
        self.seed = 0


def _source_getter(reference: ReferenceInput, units: dict[str, ControlUnit], step: _Step,
                   keys: SignalKeys = None) -> Getter:
    """A getter of a reference-like source this step: what ``make_reference_function`` reads.

    A constant, one unit's output or one signal is read directly (one call per
    read); a sum reads this step's signals through ``step`` (by name, or with
    ``keys`` by position).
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
        name = reference.signal if keys is None else keys[reference.signal]
        if scale == 1.0 and offset == 0.0:
            return lambda: step.signals[name]
        return lambda: step.signals[name] * scale + offset
    read = make_reference_function(reference, units, keys)
    return lambda: read(step.signals)


class _Context:
    """The :class:`~pct_core.control.functions.FunctionContext` of one unit."""

    def __init__(self, unit: str, units: dict[str, ControlUnit], step: _Step,
                 keys: SignalKeys = None) -> None:
        self.unit, self._units, self._step, self._keys = unit, units, step, keys

    def signal(self, name: str) -> Getter:
        step = self._step
        key = name if self._keys is None else self._keys[name]
        return lambda: step.signals[key]

    def source(self, reference: ReferenceInput) -> Getter:
        return _source_getter(reference, self._units, self._step, self._keys)

    def rng(self) -> np.random.Generator:
        return np.random.default_rng([self._step.seed, zlib.crc32(self.unit.encode())])


class Hierarchy:
    """A compiled PCT hierarchy plus its actuator: ``step(signals) -> action``.

    With ``signal_order`` (the perceiver's signals, each once, in the order of
    its :meth:`~pct_core.api.PositionalPerceiver.perceive_values`) the
    hierarchy reads its signals **by position**: every reader is compiled
    against the layout :attr:`signal_layout` (those signals, then the core ones:
    ``press_rate``, ``episode_step``, ``episode_frame``, ``press_rate_<axis>``) and
    :meth:`step_values` takes the perceiver's values as they come, with no
    dict built. :meth:`step` still takes a dict of the signals (it puts them in
    that layout first), so both forms give the same numbers.
    """

    def __init__(self, checked: HierarchySource,
                 signal_order: Sequence[str] | None = None) -> None:
        spec = checked.spec
        self.levels = dict(checked.levels)
        self._step = _Step()
        self._episode_step = 0
        """Steps since the last :meth:`reset`: the ``episode_step`` signal."""
        self._frameskip = max(1, int(checked.env_info.frameskip))
        """Emulator frames per step: ``episode_frame`` is ``episode_step`` times this."""
        keys: dict[str, int] | None = None
        self.signal_layout: tuple[str, ...] | None = None
        """With ``signal_order``: every signal's name, by its position in :attr:`signal_values`."""
        self.signal_values: list[float] = []
        """With ``signal_order``: this step's signals in the :attr:`signal_layout` (one list,
        rewritten every step)."""
        if signal_order is not None:
            self.signal_layout = layout = (*signal_order, *CORE_SIGNALS,
                                           *axis_press_rate_signals(spec.actuator))
            keys = {name: i for i, name in enumerate(layout)}
            if len(keys) != len(layout):
                raise ValueError(f"signal_order names a signal twice: {list(signal_order)}")
            self.signal_values = [0.0] * len(layout)
            self._step.signals = self.signal_values  # type: ignore[assignment]
        self._keys = keys
        built: dict[str, ControlUnit] = {}
        for name in checked.order:  # sources first: a factory may ask for their getters
            entry, params = checked.outputs[name]
            function = entry.factory(params, _Context(name, built, self._step, keys))
            built[name] = ControlUnit(name, spec.units[name].gain, function)
        self.units: dict[str, ControlUnit] = {name: built[name] for name in spec.units}
        self.order = checked.order
        self.perception_order = checked.perception_order or self.order
        perceives_units = any(u.perception.units for u in spec.units.values())
        perceptions = {name: compiled_input(spec.units[name].perception, self.units, keys)
                       for name in spec.units}
        references = {name: compiled_reference(spec.units[name].reference, self.units, keys)
                      for name in spec.units}
        self._perceive: list[tuple[ControlUnit, SignalFunction]] = []
        if perceives_units:  # two passes: perceptions bottom-up, then control top-down
            self._perceive = [(self.units[n], make_input_function(spec.units[n].perception,
                                                                  self.units, keys))
                              for n in self.perception_order]
            perceptions = {n: perception_of(self.units[n]) for n in self.order}
        # else one fused pass (see the module docstring)
        self._plan: list[UnitStep] = [fuse_unit(self.units[n], references[n], perceptions[n])
                                      for n in self.order]
        """Every unit's step (:func:`~pct_core.control.fused.fuse_unit`), in control order."""
        self._references, self._perceptions = references, perceptions
        """What each unit's fused step was built from: :meth:`retune` builds it again."""
        self._inputs = {name: spec.units[name].perception for name in spec.units}
        """Each unit's input function as it is now (:meth:`retune` may change its weights)."""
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
        if keys is not None:
            self.actuator.read_signals_by(keys)
            self.step = self._step_dict  # type: ignore[method-assign]
            self.step_values = self._positional_step()  # type: ignore[method-assign]
        elif not self._perceive and self._one_axis and not self._axis_signals:
            self.step = self._step_one_pass  # type: ignore[method-assign]

    def parameter(self, unit: str, kind: str, key: str | None = None) -> float:
        """A parameter :meth:`retune` may change, as it is now: a unit's ``gain``, its
        ``limit`` (the half-width of its output limit) or the ``weight`` of signal ``key`` in its
        input function."""
        control = self.units[unit]
        if kind == "gain":
            return control.gain
        if kind == "limit":
            low, high = _limits_of(control)
            return (high - low) / 2.0
        if kind == "weight":
            return self._inputs[unit].signals[key]  # type: ignore[index]
        raise ValueError(f"unknown parameter kind {kind!r} (allowed: gain, limit, weight)")

    def reader(self, source: ReferenceInput) -> Getter:
        """A reader of ``source`` (written as a reference is: a signal, a unit's output, or a
        sum) at the last step: what an observer of the hierarchy (a reorganisation's gate)
        reads after :meth:`step`, without changing anything."""
        return _source_getter(source, self.units, self._step, self._keys)

    def input_of(self, unit: str) -> PerceptionInput:
        """``unit``'s input function as it is now (:meth:`retune` may have changed its weights)."""
        return self._inputs[unit]

    def retune(self, changes: dict[tuple[str, str, str | None], float]) -> None:
        """Set parameters while playing (reorganisation): ``(unit, kind, key) -> value``.

        ``kind`` is ``gain``, ``limit`` (the output limit's half-width; its centre is kept) or
        ``weight`` (of signal ``key`` in the unit's input function). The changed units' fused
        steps are built again from the new values, so the next step computes exactly what a
        hierarchy built with those values would; the output functions' state (an
        integrator's value) is kept. A hierarchy that is never retuned is never rebuilt.
        """
        touched: set[str] = set()
        weights: dict[str, dict[str, float]] = {}
        for (unit, kind, key), value in changes.items():
            control = self.units[unit]
            touched.add(unit)
            if kind == "gain":
                control.gain = float(value)
            elif kind == "limit":
                low, high = _limits_of(control)
                centre = (low + high) / 2.0
                control.function.low = centre - value  # type: ignore[attr-defined]
                control.function.high = centre + value  # type: ignore[attr-defined]
            elif kind == "weight":
                signals = weights.setdefault(unit, dict(self._inputs[unit].signals))
                signals[str(key)] = float(value)
            else:
                raise ValueError(f"unknown parameter kind {kind!r} (allowed: gain, limit, "
                                 "weight)")
        for unit, signals in weights.items():
            self._set_input(unit, self._inputs[unit].model_copy(update={"signals": signals}))
        for index, name in enumerate(self.order):
            if name in touched:
                self._plan[index] = fuse_unit(self.units[name], self._references[name],
                                              self._perceptions[name])
        if self._keys is not None:
            self.step_values = self._positional_step()  # type: ignore[method-assign]

    def _set_input(self, unit: str, spec: PerceptionInput) -> None:
        """Give ``unit`` the input function ``spec`` (its fused step is built again after)."""
        self._inputs[unit] = spec
        control = self.units[unit]
        if self._perceive:  # two passes: the perception is read in its own pass
            self._perceive = [(u, make_input_function(spec, self.units, self._keys))
                              if u is control else (u, read) for u, read in self._perceive]
        else:
            self._perceptions[unit] = compiled_input(spec, self.units, self._keys)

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
        signals["episode_frame"] = float(self._episode_step * self._frameskip)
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
        signals["episode_frame"] = float(self._episode_step * self._frameskip)
        self._episode_step += 1
        self._step.signals = signals
        for step in self._plan:
            step(signals)
        return self.actuator.act_one(self.input_unit.output, signals)

    def step_values(self, values: Sequence[float]) -> int:
        """:meth:`step` on this frame's signals given by position: ``values[i]`` is signal
        ``signal_order[i]``, exactly one value each (a hierarchy built with ``signal_order``
        only; the agent checks the values first)."""
        raise TypeError("step_values needs a hierarchy built with signal_order")

    def _step_dict(self, signals: Signals) -> int:
        """:meth:`step` of a hierarchy that reads by position: the dict's signals put in the
        layout, then :meth:`step_values`; the core signals are written into the dict too."""
        layout = self.signal_layout
        assert layout is not None
        n = len(layout) - len(CORE_SIGNALS) - len(self._axis_signals)
        action = self.step_values([signals[name] for name in layout[:n]])
        values = self.signal_values
        for i in range(n, len(layout)):
            signals[layout[i]] = values[i]
        return action

    def _positional_step(self):  # noqa: ANN202 - Callable[[Sequence[float]], int]
        """The per-step call of :meth:`step_values`, with everything it reads bound once."""
        layout, buf = self.signal_layout, self.signal_values
        assert layout is not None
        n = len(layout) - len(CORE_SIGNALS) - len(self._axis_signals)
        clock = n + 1  # the episode_step signal's position (press_rate's is n)
        frames = n + 2  # episode_frame's
        frameskip = self._frameskip
        axes = tuple((self._keys[name], axis)  # type: ignore[index]
                     for name, axis in self._axis_signals)
        first, plan, perceive = self._first_axis, tuple(self._plan), tuple(self._perceive)
        actuator, unit, drive_units = self.actuator, self.input_unit, self.drive_units
        act_one, act = actuator.act_one, actuator.act
        hierarchy, one_axis = self, self._one_axis

        def step_values(values: Sequence[float]) -> int:
            buf[:n] = values
            buf[n] = first.press_rate
            e = hierarchy._episode_step
            buf[clock] = float(e)
            buf[frames] = float(e * frameskip)
            hierarchy._episode_step = e + 1
            for i, axis in axes:
                buf[i] = axis.press_rate
            for unit_, perception in perceive:
                unit_.perception = perception(buf)
            for step in plan:
                step(buf)
            if one_axis:
                return act_one(unit.output, buf)
            return act([u.output for u in drive_units], buf)
        return step_values
