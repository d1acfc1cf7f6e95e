"""The maths of control units: comparator, gain and every output function."""

import math

import pytest

from pct_core.control.units import (
    ControlUnit,
    Integrator,
    LeakyIntegrator,
    Limit,
    Proportional,
    Sign,
)


def test_comparator_and_gain():
    unit = ControlUnit("u", gain=2.5, function=Proportional())
    out = unit.step(reference=10.0, perception=4.0)
    assert unit.error == 6.0
    assert out == unit.output == 15.0
    assert (unit.reference, unit.perception) == (10.0, 4.0)


def test_negative_gain_reverses_the_output():
    unit = ControlUnit("u", gain=-1.0, function=Proportional())
    assert unit.step(0.0, 3.0) == 3.0


def test_proportional_with_optional_clip():
    assert Proportional()(123.0) == 123.0
    clipped = Proportional(-1.0, 2.0)
    assert [clipped(v) for v in (-5.0, 0.5, 5.0)] == [-1.0, 0.5, 2.0]


def test_limit_clips_to_both_bounds():
    f = Limit(-6.0, 6.0)
    assert [f(v) for v in (-100.0, -6.0, 3.0, 6.0, 7.5)] == [-6.0, -6.0, 3.0, 6.0, 6.0]


def test_integrator_accumulates_and_clips_without_windup():
    f = Integrator(-2.0, 2.0)
    assert [f(1.0) for _ in range(4)] == [1.0, 2.0, 2.0, 2.0]
    assert f(-1.0) == 1.0  # no stored excess beyond the limit: anti-windup
    f.reset()
    assert f.value == 0.0


def test_leaky_integrator_follows_the_published_update():
    f = LeakyIntegrator(slow=4.0)
    v = 0.0
    for drive in (8.0, 8.0, 0.0, -4.0):
        v += (drive - v) / 4.0
        assert f(drive) == pytest.approx(v)
    # a constant drive is approached geometrically, never overshot
    f.reset()
    values = [f(10.0) for _ in range(50)]
    assert all(a < b for a, b in zip(values, values[1:]))
    assert values[-1] == pytest.approx(10.0, abs=1e-4)


def test_leaky_integrator_with_slow_one_is_proportional():
    f = LeakyIntegrator(slow=1.0)
    assert [f(v) for v in (3.0, -2.0)] == [3.0, -2.0]


def test_leaky_integrator_rejects_slow_below_one():
    with pytest.raises(ValueError, match="slow must be >= 1"):
        LeakyIntegrator(slow=0.5)


def test_sign_with_dead_band():
    f = Sign(dead_band=0.5)
    assert [f(v) for v in (-2.0, -0.5, 0.0, 0.4, 0.6)] == [-1.0, 0.0, 0.0, 0.0, 1.0]
    assert Sign()(1e-9) == 1.0


def test_reset_clears_signals_and_state():
    unit = ControlUnit("u", gain=1.0, function=Integrator())
    unit.step(1.0, 0.0)
    unit.step(1.0, 0.0)
    assert unit.output == 2.0
    unit.reset()
    assert (unit.reference, unit.perception, unit.error, unit.output) == (0.0, 0.0, 0.0, 0.0)
    assert unit.step(1.0, 0.0) == 1.0


def test_unbounded_default_limits():
    f = Integrator()
    assert f.low == -math.inf and f.high == math.inf
