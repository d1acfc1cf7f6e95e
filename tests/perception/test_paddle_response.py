"""The two-stage paddle model (pct_perception.paddle_response): its maths, exactly."""

from __future__ import annotations

import math

import pytest

from pct_perception.paddle_response import PaddleResponse


def test_one_press_from_rest_follows_the_set_point_a_frame_late_halving_the_gap() -> None:
    model = PaddleResponse(step_px=6.0, sticky=0.0)
    # set-point 6, 12, 18, 24 then held; drawn: half the gap to the previous frame's set-point
    assert model.drawn(model.inputs([1, 0], [0])) == [0.0, 3.0, 7.5, 12.75, 18.375, 21.1875,
                                                      22.59375, 23.296875]


def test_delays_are_a_distribution_and_sticky_zero_means_none() -> None:
    for sticky in (0.0, 0.25, 0.6):
        delays = PaddleResponse(step_px=5.5, sticky=sticky).delays()
        assert math.isclose(sum(p for _, p in delays), 1.0)
    assert PaddleResponse(step_px=5.5, sticky=0.0).delays() == [(0, 1.0)]
    assert PaddleResponse(step_px=5.5, sticky=0.25).delays()[:2] == [(0, 0.75), (1, 0.1875)]


def test_a_late_change_keeps_the_old_press_for_those_frames() -> None:
    model = PaddleResponse(step_px=5.5, frameskip=4)
    assert model.inputs([0, 1, 1, -1], [1, 2]) == [0] * 4 + [0, 1, 1, 1] + [1] * 4 + [1, 1, -1, -1]
    assert model.inputs([1], [], before=-1) == [1, 1, 1, 1]  # a missing delay counts as 0
    assert model.inputs([1, 0], [9], before=1) == [1] * 8  # at most a whole step late


def test_paths_without_sticky_frames_are_one_certain_path_anchored_on_the_paddle() -> None:
    model = PaddleResponse(step_px=5.5, sticky=0.0)
    paths = model.paths([0, 0], [40.0, 40.0, 40.0], [1, 0])
    assert len(paths) == 1
    xs, p = paths[0]
    assert p == 1.0
    assert len(xs) == 8
    expected = model.drawn(model.inputs([0, 0, 1, 0], [0]))[8:]
    assert xs == pytest.approx([40.0 + x for x in expected])


def test_sticky_paths_sum_to_one_and_a_press_lands_on_average_one_step_of_frames_on() -> None:
    model = PaddleResponse(step_px=5.5, sticky=0.25, min_probability=0.0)
    paths = model.paths([0, 0], [40.0, 40.0, 40.0], [1, 0, 0, 0])
    assert math.isclose(sum(p for _, p in paths), 1.0)
    # the press starts 0-4 frames late and ends as late: on average 4 frames, 22 px
    mean_end = sum(xs[-1] * p for xs, p in paths)
    assert mean_end == pytest.approx(40.0 + 22.0, abs=0.5)
    ends = {round(xs[-1] - 40.0) for xs, _ in paths}
    assert {16, 22, 27} <= ends  # a frame short, on time, a frame long


def test_the_walls_hold_the_drawn_paddle() -> None:
    model = PaddleResponse(step_px=5.5)
    for xs, _ in model.paths([1, 1], [130.0, 140.0, 148.0], [1, 1], low=15.5, high=151.5):
        assert all(15.5 <= x <= 151.5 for x in xs)
        assert xs[-1] == 151.5


def test_the_seen_motion_picks_the_delay_that_explains_it() -> None:
    """A press seen to move the paddle as a press one frame late does was one frame late: the
    model then expects the paddle to settle 3 frames of set-point on, plus the frames the
    release itself may come late (on average 0.332 at sticky 0.25), not 4 plus those."""
    model = PaddleResponse(step_px=5.5, sticky=0.25, motion_sigma=0.5, min_probability=0.0)
    late = model.drawn(model.inputs([0, 0, 1], [1]))
    seen = [50.0, 50.0, 50.0, 50.0 + late[11]]
    paths = model.paths([0, 0, 1], seen, [0, 0])
    mean_end = sum(xs[-1] * p for xs, p in paths)
    assert mean_end == pytest.approx(50.0 + 3.332 * 5.5, abs=0.2)
    on_time = model.drawn(model.inputs([0, 0, 1], [0]))
    paths = model.paths([0, 0, 1], [50.0, 50.0, 50.0, 50.0 + on_time[11]], [0, 0])
    assert sum(xs[-1] * p for xs, p in paths) == pytest.approx(50.0 + 4.332 * 5.5, abs=0.2)


@pytest.mark.parametrize("kwargs", [{"follow": 0.0}, {"follow": 1.5}, {"frameskip": 0},
                                    {"sticky": 1.0}, {"sticky": -0.1}, {"max_delay": -1},
                                    {"motion_sigma": 0.0}])
def test_bad_parameters_are_refused_naming_them(kwargs: dict) -> None:
    with pytest.raises(ValueError, match=next(iter(kwargs)).split("_")[0]):
        PaddleResponse(step_px=5.5, **kwargs)


def test_seen_must_have_one_position_more_than_the_presses() -> None:
    with pytest.raises(ValueError, match="one position more"):
        PaddleResponse(step_px=5.5).paths([0, 1], [1.0, 2.0], [0])


def test_hit_probability_is_the_mass_of_the_paths_that_meet_a_target() -> None:
    model = PaddleResponse(step_px=5.5, sticky=0.25)
    history = model.states([0, 1, -1, 1], [60.0, 60.0, 70.0, 68.0, 75.0])
    targets = [None] * 5 + [80.0, 81.0, 82.0]
    for plan in ([0, 0], [1, 0], [-1, 1], [1, 1]):
        paths = model.paths_from(history, plan, 15.5, 151.5)
        expected = sum(p for xs, p in paths
                       if any(t is not None and abs(t - x) <= 6.0 for t, x in zip(targets, xs)))
        assert model.hit_probability(history, plan, targets, 6.0, 15.5, 151.5) == expected
    assert model.hit_probability(history, [0, 0], [None] * 8, 6.0) == 0.0
    assert 0.5 < model.hit_probability(history, [0, 0], targets, 6.0) <= 1.0  # rest: ~84.7 px
