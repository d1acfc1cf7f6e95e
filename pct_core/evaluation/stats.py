"""Summary statistics of an evaluation's scores."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from pct_core.evaluation.store import Episode
from pct_core.games import game_facts
from pct_core.play.runner import END_REASONS, FROZEN, MAX_FRAMES

BOOTSTRAP_RESAMPLES = 10_000
BOOTSTRAP_SEED = 0


def bootstrap_ci(scores: Sequence[float], level: float = 0.95,
                 resamples: int = BOOTSTRAP_RESAMPLES, seed: int = BOOTSTRAP_SEED) -> tuple[float, float]:
    """Percentile bootstrap interval of the mean (deterministic: a fixed resampling seed)."""
    values = np.asarray(scores, dtype=float)
    if values.size == 0:
        return (float("nan"), float("nan"))
    if values.size == 1:
        return (float(values[0]), float(values[0]))
    rng = np.random.default_rng(seed)
    means = np.empty(resamples)
    chunk = max(1, 2_000_000 // values.size)
    for start in range(0, resamples, chunk):
        stop = min(resamples, start + chunk)
        picks = rng.integers(0, values.size, size=(stop - start, values.size))
        means[start:stop] = values[picks].mean(axis=1)
    tail = (1.0 - level) / 2.0
    low, high = np.quantile(means, [tail, 1.0 - tail])
    return (float(low), float(high))


def summarize(episodes: Sequence[Episode], game: str) -> dict[str, Any]:
    """n, mean, std, median, min, max, 95% CI, perfect-game fraction, errors, totals.

    Episodes are taken in episode order, whatever order they finished in, so the
    bootstrap interval is the same for the same scores.
    """
    episodes = sorted(episodes, key=lambda e: e.episode)
    ok = [e for e in episodes if e.ok]
    errors = [e for e in episodes if not e.ok]
    scores = np.asarray([e.score for e in ok], dtype=float)
    facts = game_facts(game)
    summary: dict[str, Any] = {"n": int(scores.size), "errors": len(errors),
                               "error_episodes": [e.episode for e in errors]}
    if scores.size:
        low, high = bootstrap_ci(scores)
        summary.update({
            "mean": float(scores.mean()),
            "std": float(scores.std(ddof=1)) if scores.size > 1 else 0.0,
            "median": float(np.median(scores)),
            "min": float(scores.min()), "max": float(scores.max()),
            "ci95": [low, high],
        })
    else:
        summary.update({k: None for k in ("mean", "std", "median", "min", "max", "ci95")})
    summary["ci_method"] = (f"percentile bootstrap of the mean, {BOOTSTRAP_RESAMPLES} resamples, "
                            f"resampling seed {BOOTSTRAP_SEED}")
    summary["std_ddof"] = 1
    summary["perfect_score"] = facts.max_score
    summary["perfect_games"] = (int((scores >= facts.max_score).sum())
                                if facts.max_score is not None else None)
    summary["perfect_fraction"] = (summary["perfect_games"] / scores.size
                                   if facts.max_score is not None and scores.size else None)
    summary["terminated"] = sum(1 for e in ok if e.terminated)
    summary["truncated"] = sum(1 for e in ok if e.truncated)
    summary["stopped_at_max_frames"] = sum(1 for e in ok if e.end_reason == MAX_FRAMES)
    summary["frozen"] = sum(1 for e in ok if e.end_reason == FROZEN)
    summary["frozen_episodes"] = [e.episode for e in ok if e.end_reason == FROZEN]
    summary["end_reasons"] = {reason: sum(1 for e in episodes if e.end_reason == reason)
                              for reason in END_REASONS}
    summary["frames_total"] = int(sum(e.frames or 0 for e in ok))
    summary["episode_seconds_total"] = float(sum(e.wall_seconds for e in episodes))
    return summary
