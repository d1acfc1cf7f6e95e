"""Powers' e-coli walk: swims on while the score improves, tumbles when it gets worse."""

from __future__ import annotations

import numpy as np
import pytest

from pct_core.tuning.ecoli import EColiWalk


def _first_move(walk: EColiWalk, start_score: float = 1.0) -> np.ndarray:
    assert np.allclose(walk.ask(), walk.position)  # the first trial is the start itself
    walk.tell(start_score)
    return walk.ask()


def test_first_trial_is_the_start_and_moves_are_one_step_long() -> None:
    walk = EColiWalk([0.5, 0.5, 0.5], step=0.1, seed=3)
    point = _first_move(walk)
    assert np.linalg.norm(point - np.array([0.5, 0.5, 0.5])) == pytest.approx(0.1)


def test_keeps_its_direction_while_the_score_improves() -> None:
    walk = EColiWalk([0.5, 0.5], step=0.05, seed=1)
    first = _first_move(walk, 1.0)
    direction = walk.direction.copy()
    assert walk.tell(2.0) is True
    assert np.allclose(walk.position, first)
    second = walk.ask()
    assert np.allclose(walk.direction, direction)
    assert np.allclose(second - first, first - np.array([0.5, 0.5]))


def test_tumbles_and_stays_when_the_score_gets_worse() -> None:
    walk = EColiWalk([0.5, 0.5], step=0.05, seed=1)
    _first_move(walk, 10.0)
    direction = walk.direction.copy()
    assert walk.tell(5.0) is False
    assert np.allclose(walk.position, [0.5, 0.5])  # back where it was best
    assert walk.score == 10.0
    assert not np.allclose(walk.direction, direction)
    assert walk.tumbles == 1
    nxt = walk.ask()
    assert np.linalg.norm(nxt - np.array([0.5, 0.5])) == pytest.approx(0.05)


def test_a_tie_moves_on_in_the_same_direction() -> None:
    walk = EColiWalk([0.5, 0.5], step=0.05, seed=2)
    first = _first_move(walk, 0.0)
    direction = walk.direction.copy()
    assert walk.tell(0.0) is True
    assert np.allclose(walk.position, first)
    assert np.allclose(walk.direction, direction)


def test_a_failed_trial_is_worse_than_anything() -> None:
    walk = EColiWalk([0.5], step=0.1, seed=0)
    _first_move(walk, -5.0)
    assert walk.tell(float("-inf")) is False
    assert walk.tumbles == 1


def test_bounds_are_respected_and_a_wall_makes_it_tumble() -> None:
    walk = EColiWalk([1.0, 0.0, 1.0], step=0.3, seed=5)
    walk.ask()
    walk.tell(0.0)
    for _ in range(200):
        point = walk.ask()
        assert np.all(point >= 0.0) and np.all(point <= 1.0)
        assert not np.allclose(point, walk.position)  # a move that stays put is never a trial
        walk.tell(float(np.sum(point)))  # climbs towards the (1, 1, 1) corner
    assert walk.position == pytest.approx([1.0, 1.0, 1.0], abs=0.05)


def _run(seed: int, n: int = 30) -> list[list[float]]:
    walk = EColiWalk([0.2, 0.7, 0.4, 0.5], step=0.15, seed=seed)
    target = np.array([0.8, 0.1, 0.6, 0.3])
    points = []
    for _ in range(n):
        point = walk.ask()
        points.append(point.tolist())
        walk.tell(-float(np.sum((point - target) ** 2)))
    return points


def test_the_same_seed_repeats_the_walk_and_another_does_not() -> None:
    assert _run(7) == _run(7)
    assert _run(7) != _run(8)


def test_improves_on_a_smooth_objective() -> None:
    points = _run(7, n=60)
    target = np.array([0.8, 0.1, 0.6, 0.3])
    distances = [np.linalg.norm(np.array(p) - target) for p in points]
    assert min(distances) < 0.5 * distances[0]


def test_bad_arguments() -> None:
    with pytest.raises(ValueError):
        EColiWalk([], step=0.1)
    with pytest.raises(ValueError):
        EColiWalk([0.5], step=0.0)
    with pytest.raises(RuntimeError):
        EColiWalk([0.5]).tell(1.0)
