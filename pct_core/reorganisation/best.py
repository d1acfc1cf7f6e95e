"""The walk's best point: which finished episode of a `pct reorganise` run ``best.yaml`` keeps.

The walk of `pct reorganise` does not settle: its gains keep wandering, and ``learnt.yaml``
keeps wherever the last episode ended. ``best.yaml`` keeps instead the values the episode
with the **lowest intrinsic error** ended with, where an episode's intrinsic error is the
CSV's ``intrinsic_error``: the mean, over the episode's measured steps (every step, or those
the gate opened), of the sum of the measured units' squared or absolute error. It is the
very measure the walk is driven by, so no score, reward or life signal enters the choice.

The choice is deterministic: an episode that measured no step (its mean says nothing) is
never chosen, and of equal errors the earliest episode is kept. It is made from the rows of
``reorganise.csv`` alone, so a resumed run chooses what an uninterrupted one does.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Protocol, TypeVar


class Finished(Protocol):
    """What the choice reads of one finished episode (an ``EpisodeRow``)."""

    @property
    def episode(self) -> int: ...

    @property
    def intrinsic_error(self) -> float: ...

    @property
    def measured(self) -> int | None: ...


Row = TypeVar("Row", bound=Finished)


def best_row(rows: Sequence[Row]) -> Row | None:
    """The row of lowest intrinsic error among those that measured a step (``measured`` None,
    a row of a run from before the column, counts as measured); the earliest of ties. None
    when no episode measured a step."""
    candidates = [row for row in rows if row.measured is None or row.measured > 0]
    if not candidates:
        return None
    return min(candidates, key=lambda row: (row.intrinsic_error, row.episode))


__all__ = ["best_row"]
