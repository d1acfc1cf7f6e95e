"""An agent: a perceiver and a hierarchy, built from a checked spec."""

from __future__ import annotations

import numpy as np

from pct_core.api import Perceiver
from pct_core.control.hierarchy import Hierarchy
from pct_core.errors import EpisodeError
from pct_core.spec.check import CheckedSpec


class Agent:
    """Perceive a frame, control, return an action: the whole closed loop on the agent side."""

    def __init__(self, checked: CheckedSpec) -> None:
        self.checked = checked
        provider = checked.provider
        try:
            self.perceiver: Perceiver = provider.factory(checked.params, checked.env_info)
        except Exception as exc:  # the plugin's own code refused or failed: one line, exit 1
            raise EpisodeError(f"perception '{provider.name}' could not be built: "
                               f"{type(exc).__name__}: {' '.join(str(exc).split())}") from None
        self.hierarchy = Hierarchy(checked)
        self.signals: dict[str, float] = {}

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
        return self.hierarchy.step(signals)
