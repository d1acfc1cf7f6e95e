"""Playing an episode while the hierarchy reorganises (:mod:`pct_core.control.reorganise`)."""

from __future__ import annotations

from collections.abc import Callable

import gymnasium as gym

import numpy as np

from pct_core.binding.check import CheckedSpec
from pct_core.control.reorganise import Reorganiser
from pct_core.limits import DEFAULT_LIMITS, TimeLimits
from pct_core.play.agent import Agent
from pct_core.play.runner import EpisodeResult, StepObserver, run_episode
from pct_core.spec.switches import SWITCH


def switch_units(checked: CheckedSpec) -> frozenset[str]:
    """The spec's switches: units a reorganisation leaves as they are."""
    return frozenset(name for name, unit in checked.spec.units.items() if unit.kind == SWITCH)


def play_reorganising(env: gym.Env, agent: Agent, reorganiser: Reorganiser, seed: int,
                      episode: int, *, rate_factor: float = 1.0, noop_max: int = 0,
                      max_frames: int | None = None,
                      limits: TimeLimits = DEFAULT_LIMITS,
                      heartbeat: Callable[[float], None] | None = None) -> EpisodeResult:
    """Play one episode (as :func:`~pct_core.play.runner.run_episode`) with ``reorganiser``
    observing every control step of ``agent``'s hierarchy.

    ``episode`` numbers the episode in its run (it seeds the walk's directions);
    ``rate_factor`` multiplies the walk's rate for the episode (``settle``). The
    observer is handed the step's reward and info by the loop and drops them: the
    reorganiser reads only the units' errors.
    """
    if reorganiser.hierarchy is not agent.hierarchy:
        raise ValueError("the reorganiser must be built on the agent's own hierarchy")
    reorganiser.start_episode(episode, rate_factor)
    return run_episode(env, agent, seed, noop_max=noop_max, max_frames=max_frames,
                       observer=observing(reorganiser), limits=limits, heartbeat=heartbeat)


def observing(reorganiser: Reorganiser) -> StepObserver:
    """A step observer that tells ``reorganiser`` a step has run. The loop hands it the step's
    reward and info; it drops them: the reorganiser reads only the units' errors."""
    observe = reorganiser.observe

    def observer(*_: object) -> None:  # step, frame, action, reward, info, agent: none used
        observe()
    return observer


class ReorganisingAgent:
    """An agent whose hierarchy reorganises while it plays (`pct eval --agent reorganising`).

    Every episode starts from the spec's own values; during it the reorganiser observes
    every step, as in `pct reorganise`, its walk seeded by ``(reorganisation.seed, the
    episode's seed)``, so an episode replays exactly. Nothing carries over between episodes:
    this measures what reorganising *while playing* does, not what values it leaves behind.
    """

    def __init__(self, checked: CheckedSpec) -> None:
        section = checked.spec.reorganisation
        if section is None:
            raise ValueError("the spec has no reorganisation: section")
        self.agent = Agent(checked)
        self.hierarchy = self.agent.hierarchy
        self.reorganiser = Reorganiser(section, self.hierarchy, fixed=switch_units(checked))
        self._start = self.reorganiser.values()

    def reset(self, frame: np.ndarray, seed: int | None = None) -> None:
        self.agent.reset(frame, seed)
        self.reorganiser.set_values(self._start)
        self.reorganiser.start_episode(0 if seed is None else seed)

    def act(self, frame: np.ndarray) -> int:
        action = self.agent.act(frame)
        self.reorganiser.observe()
        return action
