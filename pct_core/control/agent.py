"""An agent: a perceiver and a hierarchy, built from a checked spec."""

from __future__ import annotations

import math
from operator import itemgetter

import numpy as np

from pct_core.api import Perceiver
from pct_core.control.hierarchy import Hierarchy
from pct_core.errors import PerceptionError, exception_line
from pct_core.spec.check import CheckedSpec


class Agent:
    """Perceive a frame, control, return an action: the whole closed loop on the agent side.

    Every step the perceiver's declared signals are checked at the cost of one
    sum: a missing signal, a value that is not a number, NaN or an infinity
    stops the episode with a :class:`~pct_core.errors.PerceptionError` naming the
    perception and the signal, instead of a controller that silently never moves.
    """

    def __init__(self, checked: CheckedSpec) -> None:
        self.checked = checked
        provider = checked.provider
        try:
            self.perceiver: Perceiver = provider.factory(checked.params, checked.env_info)
        except (Exception, SystemExit) as exc:  # the plugin's code: one line, exit code 1
            raise PerceptionError(f"perception '{provider.name}' could not be built: "
                                  f"{exception_line(exc)}") from None
        self.hierarchy = Hierarchy(checked)
        self.signals: dict[str, float] = {}
        self._declared = names = tuple(provider.signals_of(checked.params))
        self._values = (itemgetter(*names) if len(names) >= 2
                        else lambda s: tuple(s[n] for n in names))

    def reset(self, frame: np.ndarray, seed: int | None = None) -> None:
        """Start a new episode whose first observation is ``frame``; ``seed`` is the episode's.

        The seed reaches the output functions that draw random numbers (``ecoli``).
        """
        self.perceiver.reset(frame)
        self.hierarchy.reset(seed)
        self.signals = {}

    def act(self, frame: np.ndarray) -> int:
        """One step of the loop: signals from the frame, then the hierarchy's action."""
        self.signals = signals = self.perceiver.perceive(frame)
        try:
            total = sum(self._values(signals))
            if total - total != 0.0:  # NaN or an infinity somewhere (or a finite overflow)
                self._check_each(signals)
        except (KeyError, TypeError, AttributeError):
            self._check_each(signals)
        return self.hierarchy.step(signals)

    def _check_each(self, signals: object) -> None:
        """Find the signal that is wrong and raise; return if every one is a finite number."""
        name = self.checked.provider.name
        if not isinstance(signals, dict):
            raise PerceptionError(f"perception '{name}' returned {type(signals).__name__}, "
                                  "not a dict of signal values")
        for signal in self._declared:
            if signal not in signals:
                raise PerceptionError(f"perception '{name}' did not return its declared "
                                      f"signal '{signal}'")
            value = signals[signal]
            if isinstance(value, str) or not isinstance(value, (int, float, np.number)):
                raise PerceptionError(f"perception '{name}' returned {type(value).__name__} "
                                      f"{value!r:.40} for signal '{signal}', not a number")
            if not math.isfinite(value):
                raise PerceptionError(f"perception '{name}' returned {value} for signal "
                                      f"'{signal}' (signals must be finite numbers)")
