"""The fused unit step and the direct readers give bit for bit what the general path gives.

The general path is the definition: ``ControlUnit.step(reference(s), perception(s))``
with the readers :func:`make_reference_function` and :func:`make_input_function`,
the output function called as it is. The fast path is what a hierarchy runs:
:func:`fuse_unit` with :func:`compiled_reference` / :func:`compiled_input`.
Random units, signals and sequences of steps (the output functions keep state)
must give the same four values on both, compared as bit patterns (so -0.0 is
not 0.0 and a NaN equals a NaN).
"""

from __future__ import annotations

import functools
import math
import struct

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from support import ROOT

from pct_core.binding.check import load_checked_spec
from pct_core.control.functions import Choose
from pct_core.control.fused import bound_call, fuse_unit
from pct_core.control.hierarchy import Hierarchy
from pct_core.control.readers import (
    compiled_input,
    compiled_reference,
    make_input_function,
    make_reference_function,
)
from pct_core.control.units import (
    ControlUnit,
    Integrator,
    LeakyIntegrator,
    Limit,
    Proportional,
    Sign,
)
from pct_core.errors import ControlError
from pct_core.spec.model import PerceptionInput, ReferenceInput

SIGNAL_NAMES = ("a", "b", "c", "d")
UNIT_NAMES = ("u", "v", "w")


def bits(value: float) -> bytes:
    """A float's bit pattern, every NaN the same."""
    return b"nan" if math.isnan(value) else struct.pack("<d", value)


def values_of(unit: ControlUnit) -> tuple[bytes, ...]:
    return tuple(bits(x) for x in (unit.reference, unit.perception, unit.error, unit.output))


class Doubling(Proportional):
    """A subclass that changes ``__call__``: it must not take proportional's inline path."""

    __slots__ = ()

    def __call__(self, drive: float) -> float:
        return 2.0 * super().__call__(drive)


class PluginLike:
    """An output function as a plugin writes one: any class with ``__call__`` and ``reset``."""

    def __init__(self) -> None:
        self.reset()

    def __call__(self, drive: float) -> float:
        self.total += drive
        return self.total * 0.5

    def reset(self) -> None:
        self.total = 0.0


finite = st.floats(min_value=-1e6, max_value=1e6, allow_nan=False, allow_infinity=False)
signal_value = st.one_of(finite, st.sampled_from([0.0, -0.0, 0.5, -0.5, 1.0, math.inf,
                                                  -math.inf, math.nan]))
weight = st.one_of(finite, st.sampled_from([1.0, -1.0, 0.0, -0.0, 0.5]))
bounds = st.one_of(
    st.just((-math.inf, math.inf)), st.sampled_from([(0.0, 1.0), (-1.0, 0.0), (-1.0, -0.0)]),
    st.tuples(finite, finite).filter(lambda p: p[0] < p[1]),
    st.tuples(st.just(-math.inf), finite), st.tuples(finite, st.just(math.inf)))


@st.composite
def output_functions(draw):
    """A maker of an output function: called twice, it gives two equal, independent ones."""
    kind = draw(st.sampled_from(["proportional", "limit", "sign", "integrator", "leaky",
                                 "doubling", "plugin"]))
    if kind == "proportional":
        return functools.partial(Proportional, *draw(bounds))
    if kind == "limit":
        return functools.partial(Limit, *draw(st.tuples(finite, finite)
                                              .filter(lambda p: p[0] < p[1])))
    if kind == "sign":
        return functools.partial(Sign, draw(st.one_of(st.just(0.0), st.floats(0.0, 100.0))))
    if kind == "integrator":
        return functools.partial(Integrator, *draw(bounds))
    if kind == "leaky":
        return functools.partial(LeakyIntegrator, draw(st.floats(1.0, 20.0)), *draw(bounds))
    return functools.partial(Doubling, *draw(bounds)) if kind == "doubling" else PluginLike


signal_weights = st.dictionaries(st.sampled_from(SIGNAL_NAMES), weight, max_size=4)
perceptions = st.one_of(
    st.sampled_from(SIGNAL_NAMES).map(lambda n: PerceptionInput.model_validate(n)),
    finite.map(lambda v: PerceptionInput.model_validate(v)),
    st.builds(lambda s, b, t: PerceptionInput.model_validate(
        {"signals": s, "bias": b, "transform": t}),
        signal_weights.filter(bool), st.one_of(st.just(0.0), finite),
        st.sampled_from(["none", "abs", "sign"])),
)
scale_offset = st.one_of(st.just((1.0, 0.0)), st.tuples(weight, weight))
references = st.one_of(
    st.builds(lambda v, so: ReferenceInput(value=v, scale=so[0], offset=so[1]), finite,
              scale_offset),
    st.builds(lambda n, so: ReferenceInput(signal=n, scale=so[0], offset=so[1]),
              st.sampled_from(SIGNAL_NAMES), scale_offset),
    st.builds(lambda n, so: ReferenceInput(unit=n, scale=so[0], offset=so[1]),
              st.sampled_from(UNIT_NAMES), scale_offset),
    st.builds(lambda us, v, so: ReferenceInput(units=us[0], signals=us[1], value=v,
                                               scale=so[0], offset=so[1]),
              st.tuples(st.dictionaries(st.sampled_from(UNIT_NAMES), weight, max_size=3),
                        signal_weights).filter(lambda us: us[0] or us[1]),
              st.one_of(st.none(), finite), scale_offset),
)


@settings(max_examples=200, deadline=None)
@given(make_function=output_functions(), gain=weight, reference=references,
       perception=perceptions,
       steps=st.lists(st.tuples(st.fixed_dictionaries({n: signal_value for n in SIGNAL_NAMES}),
                                st.lists(signal_value, min_size=3, max_size=3)),
                      min_size=1, max_size=6))
def test_fused_unit_gives_what_control_unit_step_gives(make_function, gain, reference,
                                                       perception, steps):
    general, fast = ControlUnit("x", gain, make_function()), ControlUnit("x", gain, make_function())
    general_sources = {n: ControlUnit(n, 1.0, Proportional()) for n in UNIT_NAMES}
    fast_sources = {n: ControlUnit(n, 1.0, Proportional()) for n in UNIT_NAMES}
    read_reference = make_reference_function(reference, general_sources)
    read_perception = make_input_function(perception, general_sources)
    step = fuse_unit(fast, compiled_reference(reference, fast_sources),
                     compiled_input(perception, fast_sources))
    for signals, outputs in steps:
        for name, value in zip(UNIT_NAMES, outputs):  # the units above: this step's outputs
            general_sources[name].output = fast_sources[name].output = value
        stops = []  # an infinity or NaN reaching a unit stops both the same way, same message
        for play in (lambda: general.step(read_reference(signals), read_perception(signals)),
                     lambda: step(dict(signals))):
            try:
                play()
                stops.append(None)
            except ControlError as exc:
                stops.append(str(exc))
        assert stops[0] == stops[1]
        assert values_of(fast) == values_of(general)
        if stops[0] is not None:
            break


def test_only_the_exact_builtin_classes_take_an_inline_path():
    doubled = ControlUnit("x", 1.0, Doubling())
    fuse_unit(doubled, 3.0, "a")({"a": 1.0})
    assert doubled.output == 4.0  # 2 * (3 - 1): the subclass's own __call__


def test_bound_call_is_the_same_call():
    class Static:
        @staticmethod
        def __call__(drive):
            return drive * 3.0

    for make in (PluginLike, Static, lambda: abs, lambda: (lambda d: d - 1.0),
                 lambda: Proportional(-1.0, 1.0)):
        assert bound_call(make())(2.5) == make()(2.5)


@pytest.mark.parametrize("terms", [1, 2, 3, 4])
def test_sums_are_added_left_to_right_units_first(terms):
    """The documented order: a reference's units' outputs, then its signals, then the constant."""
    rng = np.random.default_rng(terms)
    units = {n: ControlUnit(n, 1.0, Proportional()) for n in UNIT_NAMES}
    names = list(UNIT_NAMES[:min(terms, 2)]), list(SIGNAL_NAMES[:terms - min(terms, 2)])
    for _ in range(200):
        w = [float(x) for x in rng.normal(0, 10, terms)]
        signals = {n: float(x) for n, x in zip(SIGNAL_NAMES, rng.normal(0, 100, 4))}
        for unit in units.values():
            unit.output = float(rng.normal(0, 100))
        value = float(rng.normal())
        spec = ReferenceInput(units=dict(zip(names[0], w)),
                              signals=dict(zip(names[1], w[len(names[0]):])), value=value)
        xs = [units[n].output for n in names[0]] + [signals[n] for n in names[1]]
        expected = w[0] * xs[0]
        if terms >= 3:  # three terms and more: 0.0 + w1*x1 + w2*x2 + ... (sum()'s order)
            expected = 0.0 + expected
        for wi, xi in zip(w[1:], xs[1:]):
            expected = expected + wi * xi
        assert make_reference_function(spec, units)(signals) == expected + value


SHIPPED = ["hierarchies/breakout.yaml", "hierarchies/pong.yaml", "hierarchies/breakout-v5.yaml",
           "hierarchies/pong-v5.yaml", "hierarchies/breakout-paper.yaml",
           "hierarchies/pong-paper.yaml", "docs/examples/graph/breakout-graph.yaml"]


@pytest.mark.parametrize("path", SHIPPED)
def test_a_shipped_hierarchy_steps_as_the_general_path_on_random_signals(path):
    """The whole fused hierarchy against its units stepped one by one through the general path
    (breakout-graph's units perceive other units: its perceptions go first, bottom-up)."""
    checked = load_checked_spec(ROOT / path)
    fast, general = Hierarchy(checked), Hierarchy(checked)
    fast.reset(5)
    general.reset(5)
    spec = checked.spec
    references = {n: make_reference_function(spec.units[n].reference, general.units)
                  for n in spec.units}
    perceptions = {n: make_input_function(spec.units[n].perception, general.units)
                   for n in spec.units}
    rng = np.random.default_rng(7)
    names = list(checked.provider.signals) + list(checked.lookahead_signals)
    for step in range(400):  # values around the thresholds the units compare with, and some far
        signals = {n: float(rng.choice([rng.uniform(-2, 2), rng.uniform(-200, 200),
                                        rng.integers(0, 3), rng.uniform(1400, 4100)]))
                   for n in names}
        general_signals = dict(signals)
        action = fast.step(signals)
        general_signals["press_rate"] = general.actuator.press_rate
        general_signals["episode_step"] = float(step)
        general._step.signals = general_signals  # what output functions read this step
        perceived = {}
        for unit_name in general.perception_order:
            perceived[unit_name] = perceptions[unit_name](general_signals)
            general.units[unit_name].perception = perceived[unit_name]
        for unit_name in general.order:
            general.units[unit_name].step(references[unit_name](general_signals),
                                          perceived[unit_name])
        assert action == general.actuator.act_one(general.input_unit.output, general_signals)
        for unit_name in spec.units:
            assert values_of(fast.units[unit_name]) == values_of(general.units[unit_name])


@settings(max_examples=300, deadline=None)
@given(st.lists(st.one_of(st.sampled_from([0.0, -0.0, 1.0, 1.0, math.nan, -math.inf]),
                          st.floats(-10, 10)), min_size=1, max_size=6))
def test_choose_picks_the_option_max_with_a_key_picked(scores):
    """``choose``'s best option, found by a loop, is ``max(..., key=(score, -index))``'s."""
    expected = max(range(len(scores)), key=lambda i: (scores[i], -i))
    choose = Choose([functools.partial(float, score) for score in scores])
    assert choose(0.0) == float(expected)
