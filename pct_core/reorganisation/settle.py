"""How fast the next episode of a run steps: the ``settle`` key of the ``reorganisation:`` section.

A walk whose step shrinks only as its error nears the intrinsic reference never rests where
that reference is not reached (under sticky actions Breakout's hand-tuned tree misses by
3.4 px at contact, docs/reorganisation.md), so the values it ends with are wherever it
wandered last. With ``settle``, the longer the run has played with its intrinsic error below
``below``, the slower it steps (Powers' reorganisation slows as intrinsic error falls); an
episode above it halves the count, so a few in a row restore the full rate. Computed from
the rows of ``reorganise.csv`` alone (each finished episode's intrinsic error and measured
steps), so a resumed run steps exactly as an uninterrupted one; no score enters it.
"""

from __future__ import annotations

from collections.abc import Sequence

from pct_core.spec.model import ReorganisationSettle


def counts(settle: ReorganisationSettle, error: float, steps: int | None) -> bool:
    """Whether an episode counts towards settling: it measured a step (a row written before
    the ``measured`` column, ``steps`` None, did) and its error is below ``settle.below``."""
    return (steps is None or steps > 0) and error < settle.below


def streak(settle: ReorganisationSettle, history: Sequence[tuple[float, int | None]]) -> int:
    """k after the episodes ``history`` (each finished episode's (intrinsic error, measured
    steps), oldest first): from 0, an episode that counts adds one, one that does not halves
    it (rounding down). One noisy episode does not undo a long streak, a real slip (a few in
    a row) does."""
    count = 0
    for error, steps in history:
        count = count + 1 if counts(settle, error, steps) else count // 2
    return count


def rate_factor(settle: ReorganisationSettle | None,
                history: Sequence[tuple[float, int | None]]) -> float:
    """What the next episode's ``rate`` is multiplied by: ``1 / (1 + k / episodes)``, k the
    :func:`streak`; 1 without ``settle``."""
    if settle is None:
        return 1.0
    return 1.0 / (1.0 + streak(settle, history) / settle.episodes)
