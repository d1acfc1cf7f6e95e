"""Human-normalised scores, the IQM and the stratified bootstrap on inputs with known answers."""

from __future__ import annotations

import numpy as np
import pytest

from pct_core.bench.aggregate import aggregate, human_normalised, iqm


def test_human_normalised_puts_random_at_0_and_human_at_1():
    assert human_normalised(1.7, 1.7, 30.5) == 0.0
    assert human_normalised(30.5, 1.7, 30.5) == 1.0
    assert human_normalised(864.0, 1.7, 30.5) == pytest.approx(29.940972, rel=1e-6)
    assert human_normalised(-4111.0, -17098.1, -4336.9) == pytest.approx(1.01770, rel=1e-4)
    with pytest.raises(ValueError):
        human_normalised(1.0, 2.0, 2.0)


def test_iqm_trims_a_quarter_from_each_end_like_scipy_trim_mean():
    assert iqm([1, 2, 3, 4, 5, 6, 7, 8]) == 4.5          # 3, 4, 5, 6
    assert iqm([8, 1, 7, 2, 6, 3, 5, 4]) == 4.5          # order does not matter
    assert iqm([100, 0, 1, 2, 3, -100, 4, 5]) == 2.5     # outliers trimmed: 1, 2, 3, 4
    assert iqm([1, 2, 3]) == 2.0                          # floor(3 / 4) = 0: the mean
    assert iqm([0, 0, 0, 0, 0, 10]) == 0.0                # floor(6 / 4) = 1 from each end
    assert iqm([7.5]) == 7.5
    assert np.allclose(iqm(np.array([[1, 2, 3, 4], [4, 4, 0, 100]]), axis=1), [2.5, 4.0])
    with pytest.raises(ValueError):
        iqm([])


def test_point_estimates_are_taken_over_the_games_means():
    result = aggregate([[1, 1, 1], [2, 2], [3, 4, 5], [0, 10]])
    # Game means 1, 2, 4, 5.
    assert result["mean"].value == 3.0
    assert result["median"].value == 3.0
    assert result["iqm"].value == 3.0                     # 2 and 4 (one trimmed each end)


def test_games_with_identical_episodes_have_no_spread():
    result = aggregate([[2, 2, 2], [5, 5], [1]])
    for name in ("mean", "median", "iqm"):
        assert result[name].ci95 == (result[name].value, result[name].value)


def test_the_bootstrap_resamples_episodes_within_each_game():
    # One game with episodes 0 and 1: a resampled mean is 0, 0.5 or 1 with probability
    # 1/4, 1/2, 1/4, so the 95% interval is [0, 1]; a constant game beside it moves it by its
    # own value only, whatever it is.
    alone = aggregate([[0.0, 1.0]])
    assert alone["mean"].ci95 == (0.0, 1.0)
    beside = aggregate([[0.0, 1.0], [10.0, 10.0, 10.0]])
    assert beside["mean"].value == 5.25
    assert beside["mean"].ci95 == (5.0, 5.5)
    # Resampling across games (not stratified) would draw 10s in place of 0s and 1s.


def test_the_bootstrap_is_deterministic_and_its_interval_holds_the_estimate():
    rng = np.random.default_rng(7)
    games = [rng.normal(loc, 1.0, size=size) for loc, size in ((0, 5), (1, 8), (3, 3), (9, 6))]
    first, second = aggregate(games), aggregate(games)
    assert first == second
    for name in ("mean", "median", "iqm"):
        low, high = first[name].ci95
        assert low < first[name].value < high
    other = aggregate(games, seed=1)
    assert other["mean"].ci95 != first["mean"].ci95
    with pytest.raises(ValueError):
        aggregate([[1.0], []])
