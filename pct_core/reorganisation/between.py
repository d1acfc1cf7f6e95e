"""The walk between episodes: ``walk: episodes`` of the ``reorganisation:`` section.

Under ``walk: play`` a group takes its e-coli steps while the hierarchy plays, each step
comparing its running measure over the last few measured steps with the one before. Under
sticky actions those few steps are noisy: the miss at one contact varies more than the
difference the gains make. Under ``walk: episodes`` the values stay fixed while an episode
plays, and the same e-coli loop runs on a slower timescale, once after each episode of `pct
reorganise`, on the episode's whole intrinsic error (each group's mean over the episode, the
CSV's ``error.<group>``):

- the episode stepped from an earlier one (the one before it, or with ``revert`` the best);
  if its error rose (``tumble: unless_falls``: did not fall) against that one's, the group
  tumbles to a new random direction, else it keeps its heading; the first episode, and one
  after a revert, always draws a new heading;
- the next episode's values are the ones it steps from moved ``rate * d / (d +
  error_scale)`` along the heading (``d`` the error above the intrinsic ``reference``, of
  the episode it steps from; ``rate`` times the ``settle`` factor), clipped into the
  bounds; a move that a bound stops entirely draws a new heading and moves along that (with
  ``at_bounds: reflect``: reflected off a bound, the heading's component turned back).

Every draw comes from a generator seeded by ``(walk seed, episode, 1)``. The next values are
computed from the rows of ``reorganise.csv`` alone, replaying every decision from the first
episode, so a resumed run steps exactly as an uninterrupted one. No score enters it.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Protocol

import numpy as np

from pct_core.control.reorganise import (
    Knob,
    bounded_move,
    no_progress,
    random_heading,
    step_length,
)
from pct_core.reorganisation.best import Reverting, start_row
from pct_core.reorganisation.settle import rate_factor
from pct_core.spec.model import ReorganisationSpec


class Episode(Reverting, Protocol):
    """What the walk reads of one finished episode (an ``EpisodeRow``): what ``revert``
    reads, and each group's error."""

    @property
    def errors(self) -> dict[str, float]: ...


def next_values(section: ReorganisationSpec, groups: Mapping[str, Sequence[Knob]],
                rows: Sequence[Episode], seed: int) -> dict[str, float]:
    """The values the episode after ``rows`` plays (empty before the first: the spec's own)."""
    if not rows:
        return {}
    revert = section.revert
    above, below = (revert.above, revert.below) if revert is not None else (None, None)
    headings: dict[str, np.ndarray] = {}
    stepped_from: Episode | None = None
    values: dict[str, float] = {}
    for i, row in enumerate(rows):
        rng = np.random.default_rng([seed, row.episode, 1])
        base = start_row(rows[: i + 1], above, below)
        assert base is not None
        factor = rate_factor(section.settle, [(r.intrinsic_error, r.measured)
                                              for r in rows[: i + 1]])
        values = dict(base.values)
        for group, knobs in groups.items():
            tumble = (stepped_from is None or base is not row
                      or no_progress(section, row.errors[group], stepped_from.errors[group]))
            if tumble or group not in headings:
                headings[group] = random_heading(rng, len(knobs))
            size = step_length(section, section.rate * factor, base.errors[group])
            x = np.array([k.coordinate(base.values[k.name]) for k in knobs])
            low = np.array([k.bounds()[0] for k in knobs])
            high = np.array([k.bounds()[1] for k in knobs])
            moved, headings[group] = bounded_move(section, x, headings[group], size, low, high)
            if size > 0.0 and np.array_equal(moved, x):  # a bound stops it: a new heading
                headings[group] = random_heading(rng, len(knobs))
                moved, headings[group] = bounded_move(section, x, headings[group], size, low,
                                                      high)
            for k, knob in enumerate(knobs):
                if moved[k] != x[k]:  # a value that did not move stays as written
                    sign = math.copysign(1.0, base.values[knob.name])
                    values[knob.name] = knob.value(float(moved[k]), sign)
        stepped_from = base
    return values


__all__ = ["next_values"]
