"""Human-normalised scores and their aggregates over games, with stratified-bootstrap intervals.

The method follows Agarwal et al. 2021 ("Deep Reinforcement Learning at the Edge
of the Statistical Precipice", NeurIPS; the ``rliable`` library), written here
with numpy alone:

* a game's human-normalised score (HNS) is ``(score - random) / (human - random)``
  with that game's published random and human figures; the game's score is the
  mean HNS over its episodes;
* the aggregates over games are the median, the mean and the interquartile mean
  (IQM: the mean of the middle 50% of the games' scores, trimming
  ``floor(n / 4)`` games from each end, like ``scipy.stats.trim_mean(x, 0.25)``);
* their 95% confidence intervals come from a stratified bootstrap: each
  resample draws, within every game separately, as many episodes as the game
  has, with replacement (the episodes of a game are its "runs"), recomputes
  every game's mean HNS and then the aggregate; the interval is the 2.5th and
  97.5th percentile of the resampled aggregates. The resampling generator has
  a fixed seed, so the same scores always give the same intervals.

rliable itself is not a dependency: it pulls in scipy, pandas, seaborn, arch and
absl-py (checked with ``pip download --no-deps rliable``, 1.2.0) for these few
lines of numpy.

One difference from rliable: its IQM trims the pooled (runs x games) scores;
here an episode is not a separately trained agent, so the aggregates are taken
over the games' means (each game counts once, whatever its number of episodes).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

RESAMPLES = 2_000
SEED = 0
LEVEL = 0.95


def human_normalised(score: float | np.ndarray, random: float, human: float) -> float | np.ndarray:
    """``(score - random) / (human - random)``: 0 is the random agent, 1 the human."""
    if human == random:
        raise ValueError("human and random scores are equal: no human-normalised score")
    return (score - random) / (human - random)


def iqm(values: Sequence[float] | np.ndarray, axis: int = -1) -> float | np.ndarray:
    """Interquartile mean: the mean after trimming ``floor(n / 4)`` values from each end."""
    array = np.sort(np.asarray(values, dtype=float), axis=axis)
    n = array.shape[axis]
    if n == 0:
        raise ValueError("the IQM of no values")
    cut = n // 4
    kept = np.take(array, np.arange(cut, n - cut), axis=axis)
    return kept.mean(axis=axis)


def _median(values: np.ndarray, axis: int = -1) -> np.ndarray:
    return np.median(values, axis=axis)


def _mean(values: np.ndarray, axis: int = -1) -> np.ndarray:
    return np.mean(values, axis=axis)


AGGREGATES: dict[str, Callable[..., np.ndarray]] = {"median": _median, "mean": _mean, "iqm": iqm}
"""The aggregates over games, by name; each takes an array and the axis of the games."""


@dataclass(frozen=True)
class Aggregate:
    name: str
    value: float
    ci95: tuple[float, float]


def aggregate(per_game: Sequence[Sequence[float]], *, resamples: int = RESAMPLES,
              seed: int = SEED, level: float = LEVEL) -> dict[str, Aggregate]:
    """Median, mean and IQM over games of each game's mean, with stratified-bootstrap CIs.

    ``per_game`` holds, per game, its episodes' human-normalised scores (at least one each).
    """
    games = [np.asarray(scores, dtype=float) for scores in per_game]
    if not games or any(g.size == 0 for g in games):
        raise ValueError("every game needs at least one episode")
    point = np.array([g.mean() for g in games])
    rng = np.random.default_rng(seed)
    resampled = np.empty((resamples, len(games)))
    for column, scores in enumerate(games):  # stratified: each game's episodes on their own
        picks = rng.integers(0, scores.size, size=(resamples, scores.size))
        resampled[:, column] = scores[picks].mean(axis=1)
    tail = (1.0 - level) / 2.0
    result = {}
    for name, function in AGGREGATES.items():
        draws = function(resampled, axis=1)
        low, high = np.quantile(draws, [tail, 1.0 - tail])
        result[name] = Aggregate(name, float(function(point)), (float(low), float(high)))
    return result


METHOD = (f"stratified bootstrap (episodes resampled within each game), {RESAMPLES} resamples, "
          f"seed {SEED}, percentile {LEVEL:.0%} intervals; aggregates over the games' mean "
          "human-normalised scores (Agarwal et al. 2021)")
