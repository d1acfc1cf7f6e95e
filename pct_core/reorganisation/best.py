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


class Reverting(Finished, Protocol):
    """What :func:`start_row` reads of one finished episode: also its ending values."""

    @property
    def values(self) -> dict[str, float]: ...


Ending = TypeVar("Ending", bound=Reverting)


def start_row(rows: Sequence[Ending], above: float | None,
              below: float | None = None) -> Ending | None:
    """The finished episode whose ending values the next episode starts from: the last one,
    or (``above`` given: the section's ``revert``) the best (:func:`best_row`) when the last
    episode's intrinsic error was above ``above`` times the best's, and (``below`` given)
    the best's was below ``below``. None before the first episode (the spec's own values)."""
    if not rows:
        return None
    last = rows[-1]
    if above is None:
        return last
    best = best_row(rows)
    if best is None or last.intrinsic_error <= above * best.intrinsic_error:
        return last
    if below is not None and not best.intrinsic_error < below:
        return last
    return best


__all__ = ["best_row", "start_row"]
