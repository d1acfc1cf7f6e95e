"""The one-object tracker on synthetic measurement sequences."""

import math

import pytest

from pct_perception.tracking import AxisVelocity, ObjectTracker


def whole_pixels(p0: float, v: float, n: int) -> list[float]:
    """Positions of an object at fractional speed drawn on whole pixels (truncated)."""
    return [float(math.floor(p0 + v * k)) for k in range(n)]


def test_axis_velocity_converges_on_fractional_speed():
    est = AxisVelocity(tolerance=1.0)
    errors = []
    for t, p in enumerate(whole_pixels(10.3, 1.5, 20)):
        est.add(t, p)
        errors.append(abs(est.velocity - 1.5))
    assert errors[1] <= 0.5
    assert max(errors[8:]) <= 0.125  # the interval width is 2/k
    assert errors[-1] <= 0.06


def test_axis_velocity_bounce_starts_a_segment_with_the_reflected_speed():
    est = AxisVelocity()
    for t, p in enumerate([0.0, 2.0, 4.0, 6.0, 8.0]):
        assert est.add(t, p) is False
    assert est.velocity == pytest.approx(2.0, abs=0.3)
    assert est.add(5, 7.0) is True  # turned back
    assert est.velocity == pytest.approx(-2.0, abs=0.3)  # provisional: reflected
    est.add(6, 5.0)
    assert est.velocity == pytest.approx(-2.0, abs=1e-9)


def test_axis_velocity_speed_change_is_detected():
    est = AxisVelocity()
    for t in range(10):
        est.add(t, 1.0 * t)
    assert est.add(10, 13.0) is True  # 4 px in one step: inconsistent with 1 px/step
    assert est.velocity == pytest.approx(4.0, abs=1.0)


def test_axis_velocity_unfolds_wall_bounces():
    # Walls at 0 and 20; 3 px/step from 12: 12, 15, 18, 19 (=21), 16 (=24), 13 (=27), ...
    est = AxisVelocity(bounds=(0.0, 20.0))
    seq = [12.0, 15.0, 18.0, 19.0, 16.0, 13.0, 10.0]
    new = [est.add(t, p) for t, p in enumerate(seq)]
    assert not any(new)  # a wall bounce is no new segment
    assert est.velocity == pytest.approx(-3.0, abs=0.3)


def test_axis_velocity_bounce_inside_a_step_keeps_the_speed():
    # Moving up at 14 px/step, bounced off something at y=83 mid-step.
    est = AxisVelocity()
    for t, p in enumerate([150.0, 136.0, 122.0, 108.0, 94.0]):
        est.add(t, p)
    est.add(5, 86.0)  # went to 80, back to 86: a short move
    est.add(6, 100.0)  # now clearly down
    assert est.velocity == pytest.approx(14.0, abs=1.0)


def test_keep_speed_reverses_at_once_on_a_short_move():
    # As above; without keep_speed the short sample reports the short move (-8 px/step).
    plain, kept = AxisVelocity(), AxisVelocity(keep_speed=True)
    for est in (plain, kept):
        for t, p in enumerate([150.0, 136.0, 122.0, 108.0, 94.0]):
            est.add(t, p)
        assert est.add(5, 86.0) is True
    assert plain.velocity == pytest.approx(-8.0, abs=1.0)
    assert kept.velocity == pytest.approx(14.0, abs=0.5)  # bounced inside the step
    assert kept.add(6, 100.0) is False  # the next sample confirms the bounce
    assert kept.velocity == pytest.approx(14.0, abs=0.5)


def test_keep_speed_a_wall_that_reflects_a_pixel_late_keeps_the_speed():
    # Walls at 7.5 and 151.5, 8 px/step to the right (a sequence seen in Breakout-v5): the ball
    # is drawn at 148.5 twice and turns a pixel beyond the wall, so after the bounce every
    # position is 2 px right of the unfolded prediction.
    seq = [84.5, 92.5, 100.5, 108.5, 116.5, 124.5, 132.5, 140.5, 148.5, 148.5, 142.5, 134.5,
           126.5]
    plain = AxisVelocity(bounds=(7.5, 151.5))
    kept = AxisVelocity(bounds=(7.5, 151.5), keep_speed=True)
    speeds: dict[bool, list[float]] = {False: [], True: []}
    for est in (plain, kept):
        for t, p in enumerate(seq):
            est.add(t, p)
            speeds[est.keep_speed].append(est.velocity)
    assert max(abs(v + 8.0) for v in speeds[True][9:]) <= 0.2
    assert max(abs(v + 8.0) for v in speeds[False][9:]) >= 1.0  # re-estimated from one sample


def test_tracker_position_velocity_and_found():
    tr = ObjectTracker(max_jump=10, lost_after=2)
    assert tr.lost and tr.predict() is None
    for k in range(6):
        tr.update((10.0 + 2 * k, 50.0 - k))
    assert tr.found and not tr.lost
    assert (tr.x, tr.y) == (20.0, 45.0)
    assert (tr.vx, tr.vy) == (pytest.approx(2.0, abs=0.3), pytest.approx(-1.0, abs=0.3))
    assert tr.predict() == pytest.approx((22.0, 44.0), abs=0.3)


def test_tracker_survives_a_one_frame_miss():
    tr = ObjectTracker(max_jump=10, lost_after=2)
    for k in range(6):
        tr.update((2.0 * k, 0.0))
    tr.update(None)
    assert not tr.found and not tr.lost
    assert tr.steps_since_seen == 1
    assert tr.x == pytest.approx(12.0, abs=0.5)  # extrapolated
    segment = tr.segment
    tr.update((14.0, 0.0))
    assert tr.segment == segment  # same path, velocity kept
    assert tr.vx == pytest.approx(2.0, abs=0.3)


def test_tracker_is_lost_after_too_many_misses():
    tr = ObjectTracker(max_jump=10, lost_after=2)
    tr.update((5.0, 5.0))
    tr.update((6.0, 5.0))
    for _ in range(3):
        tr.update(None)
    assert tr.lost and tr.predict() is None
    assert (tr.x, tr.y) == pytest.approx((9.0, 5.0))  # last extrapolation is kept
    tr.update((100.0, 100.0))  # reacquired: a new object, velocity reset
    assert (tr.vx, tr.vy) == (0.0, 0.0)
    assert not tr.lost


def test_tracker_resets_velocity_on_a_jump():
    tr = ObjectTracker(max_jump=10, lost_after=5)
    for k in range(5):
        tr.update((50.0 + 2 * k, 100.0 + 2 * k))
    segment = tr.segment
    tr.update((80.0, 120.0))  # respawned elsewhere
    assert tr.segment == segment + 1
    assert (tr.vx, tr.vy) == (0.0, 0.0)
    assert (tr.x, tr.y) == (80.0, 120.0)


def test_tracker_prediction_reflects_off_bounds():
    tr = ObjectTracker(max_jump=10, lost_after=5, x_bounds=(0.0, 20.0))
    for k in range(4):
        tr.update((12.0 + 2 * k, 0.0))  # 12, 14, 16, 18
    x, _ = tr.predict(3)  # free 24 -> 16
    assert x == pytest.approx(16.0, abs=0.5)


def test_tracker_reset_forgets():
    tr = ObjectTracker()
    tr.update((1.0, 2.0))
    tr.reset()
    assert tr.lost and not tr.ever_seen and tr.t == 0
