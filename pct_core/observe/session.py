"""Playing one observed episode: the set-up ``pct record`` and ``pct trace`` share."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from pct_core.binding.check import CheckedSpec, load_checked_spec
from pct_core.binding.envs import make_env
from pct_core.limits import DEFAULT_LIMITS, within_step_limit
from pct_core.play.agent import Agent
from pct_core.play.runner import (
    EpisodeResult,
    EpisodeSettings,
    StepObserver,
    run_episode,
)


def fan_out(observers: Sequence[StepObserver]) -> StepObserver:
    """One observer calling each of ``observers`` in turn."""
    if len(observers) == 1:
        return observers[0]

    def observe(step: int, frame: np.ndarray, action: int, reward: float,
                info: dict[str, Any], agent: Agent) -> None:
        for observer in observers:
            observer(step, frame, action, reward, info, agent)
    return observe


def load(spec_path: str) -> tuple[CheckedSpec, Agent]:
    """The checked spec and a fresh agent (raises ``SpecError`` with one line per problem)."""
    checked = load_checked_spec(spec_path)
    return checked, within_step_limit(DEFAULT_LIMITS, "building the agent", lambda: Agent(checked))


def play(checked: CheckedSpec, agent: Agent, settings: EpisodeSettings,
         observer: StepObserver) -> EpisodeResult:
    """Play one episode on a new environment, reporting every agent step to ``observer``."""
    env = make_env(checked.spec.env)
    try:
        return run_episode(env, agent, settings.seed, noop_max=settings.noop_max,
                           max_frames=settings.max_frames, observer=observer)
    finally:
        env.close()
