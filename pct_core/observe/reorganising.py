"""Trace columns of a hierarchy that reorganises while it plays (`pct trace --reorganising`).

After the columns of :mod:`pct_core.observe.trace`, a trace of a reorganising episode has,
every step (see docs/observing.md):

* ``reorg.measure.<group>``: each walk's running measure of its intrinsic error (what its
  e-coli steps compare; `nan` before its first measured step);
* ``reorg.measured``: 1 on the steps the measures were updated and ``every`` counts (every
  step, or those the section's ``gate`` opened; its ``outside`` weight updates them on the
  closed steps too, which stay 0 here), else 0;
* ``reorg.<unit>.<kind>[.<signal>]``: every reorganised parameter's value after the step
  (``reorg.distance.gain``, ``reorg.press.limit``, ``reorg.distance.weight.paddle_x``).

`pct plot` draws them below the levels (:func:`reorganisation_columns` finds them).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:  # the plot reads the columns without the control layer
    from pct_core.control.reorganise import Reorganiser

PREFIX = "reorg."
MEASURE_PREFIX = PREFIX + "measure."
MEASURED = PREFIX + "measured"


class ReorganisationColumns:
    """The reorganisation's columns of one trace: their names, and their values each step."""

    def __init__(self, reorganiser: Reorganiser) -> None:
        self._reorganiser = reorganiser
        self._groups = list(reorganiser.group_errors())
        self._knobs = [knob.name for knob in reorganiser.knobs]
        self.columns = ([MEASURE_PREFIX + g for g in self._groups] + [MEASURED]
                        + [PREFIX + k for k in self._knobs])
        self._last = 0

    def values(self) -> list[float]:
        """This step's values, in :attr:`columns` order (NaN: no measure yet)."""
        reorganiser = self._reorganiser
        measures = reorganiser.measures()
        measured = reorganiser.measured_steps
        opened = 1.0 if measured != self._last else 0.0
        self._last = measured
        values = reorganiser.values()
        return ([measures[g] if measures[g] is not None else float("nan")
                 for g in self._groups] + [opened] + [values[k] for k in self._knobs])


def reorganisation_columns(columns: Mapping[str, np.ndarray]
                           ) -> tuple[dict[str, np.ndarray], dict[str, np.ndarray]]:
    """A trace's reorganisation columns: (group -> its measure, parameter -> its values);
    both empty for a trace of a hierarchy that did not reorganise."""
    measures = {name[len(MEASURE_PREFIX):]: values for name, values in columns.items()
                if name.startswith(MEASURE_PREFIX)}
    parameters = {name[len(PREFIX):]: values for name, values in columns.items()
                  if name.startswith(PREFIX) and not name.startswith(MEASURE_PREFIX)
                  and name != MEASURED}
    return measures, parameters
