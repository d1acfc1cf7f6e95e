"""How fast the next episode of a run steps: the ``settle`` key of the ``reorganisation:`` section.

A walk whose step shrinks only when its error is at a fixed intrinsic reference never rests
when that reference cannot be reached (under sticky actions Breakout's hand-tuned tree
misses by 3.4 px at contact, docs/reorganisation.md), so the values it ends with are
wherever it wandered last. With ``settle``, the walk's own floor says what good is: the
longer the run has played near the lowest intrinsic error it has seen, the slower it steps
(Powers' reorganisation slows as intrinsic error falls), and an episode far above the floor
restores the full rate. Computed from the rows of ``reorganise.csv`` alone (the intrinsic
error and measured steps of each finished episode), so a resumed run steps exactly as an
uninterrupted one; no score enters it.
"""

from __future__ import annotations

from collections.abc import Sequence

from pct_core.spec.model import ReorganisationSettle


def measured(error: float, steps: int | None) -> bool:
    """Whether an episode's intrinsic error counts: it measured at least one step (a row
    written before the ``measured`` column, ``steps`` None, counts)."""
    return steps is None or steps > 0


def streak(settle: ReorganisationSettle, history: Sequence[tuple[float, int | None]]) -> int:
    """How many of the last episodes in a row were near the floor: ``history`` is each
    finished episode's (intrinsic error, measured steps), oldest first."""
    errors = [e for e, steps in history if measured(e, steps)]
    if not errors:
        return 0
    ceiling = settle.near * min(errors)
    count = 0
    for error, steps in reversed(history):
        if not measured(error, steps) or error > ceiling:
            break
        count += 1
    return count


def rate_factor(settle: ReorganisationSettle | None,
                history: Sequence[tuple[float, int | None]]) -> float:
    """What the next episode's ``rate`` is multiplied by: ``1 / (1 + k / episodes)``, k the
    :func:`streak`; 1 without ``settle``."""
    if settle is None:
        return 1.0
    return 1.0 / (1.0 + streak(settle, history) / settle.episodes)
