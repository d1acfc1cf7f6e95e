"""What picks the actions in an evaluation: the kinds of agent `pct eval --agent` knows.

An evaluation plays every episode through the same loop
(:func:`pct_core.play.runner.run_episode`: seeds, no-op starts, freeze rules,
frame caps); only the thing that turns a frame into an action differs. Each
kind here says, for a plan, how a worker prepares it once (``prepare``), which
environment it plays (``env_spec``), how one episode's action picker is built
(``build``) and how one episode is replayed alone (``replay``). The kinds sit
in :data:`AGENT_KINDS`, looked up by the plan's ``agent`` name: adding one is
adding an entry, not an if-chain in the runner.

* ``hierarchy``: the spec's PCT hierarchy (perception plugin, units,
  actuator): what `pct eval` has always played.
* ``reorganising``: the spec's hierarchy reorganising while it plays, as its
  ``reorganisation:`` section says (see docs/reorganisation.md), every episode from the
  spec's own values; the section is then part of the spec hash.
* ``random``: uniformly random actions over the environment's action set (the
  minimal set under ``paper``, all 18 under ``machado``), drawn from a
  generator seeded from the episode's seed, so the same seed gives the same
  actions and score. It needs no perception plugin and reads nothing from the
  frames: the floor every published human-normalised score is measured from.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any, Protocol

import gymnasium as gym
import numpy as np

from pct_core.binding.check import CheckedSpec
from pct_core.evaluation.plan import EvalPlan, check_plan
from pct_core.evaluation.store import SPEC_COPY
from pct_core.play.agent import Agent
from pct_core.play.reorganise import ReorganisingAgent
from pct_core.plugins.registry import PluginRegistry
from pct_core.spec.model import EnvSpec

HIERARCHY, RANDOM, REORGANISING = "hierarchy", "random", "reorganising"
DEFAULT_AGENT = HIERARCHY

RANDOM_SALT = 0x52414E44
"""Mixed with the episode seed, so the random agent's draws differ from the no-op count's."""


class ActionPicker(Protocol):
    """What the episode loop drives: ``reset`` at the start of an episode, ``act`` every step."""

    def reset(self, frame: np.ndarray, seed: int | None = None) -> None: ...

    def act(self, frame: np.ndarray) -> int: ...


class RandomAgent:
    """Uniformly random actions over ``actions``; re-seeded from each episode's seed at reset."""

    def __init__(self, actions: int) -> None:
        if actions < 1:
            raise ValueError(f"an action set of {actions} actions")
        self.actions = actions
        self.rng = np.random.default_rng([0, RANDOM_SALT])

    def reset(self, frame: np.ndarray, seed: int | None = None) -> None:
        self.rng = np.random.default_rng([0 if seed is None else seed, RANDOM_SALT])

    def act(self, frame: np.ndarray) -> int:
        return int(self.rng.integers(self.actions))


class AgentKind(Protocol):
    """One kind of agent an evaluation can play (see the module docstring)."""

    name: str
    summary: str

    def prepare(self, plan: EvalPlan, registry: PluginRegistry) -> Any:
        """What a worker makes once per plan (e.g. the checked spec)."""

    def env_spec(self, prepared: Any, plan: EvalPlan) -> EnvSpec:
        """The environment the plan's episodes are played in."""

    def build(self, prepared: Any, env: gym.Env) -> ActionPicker:
        """A fresh action picker for one episode."""

    def replay(self, results_path: Path, plan: EvalPlan, seed: int) -> str:
        """The command that plays the episode with ``seed`` alone."""


@dataclass(frozen=True)
class HierarchyKind:
    """The spec's PCT hierarchy."""

    name: str = HIERARCHY
    summary: str = "the spec's PCT hierarchy (default)"

    def prepare(self, plan: EvalPlan, registry: PluginRegistry) -> CheckedSpec:
        return check_plan(plan, registry)

    def env_spec(self, prepared: CheckedSpec, plan: EvalPlan) -> EnvSpec:
        return prepared.spec.env

    def build(self, prepared: CheckedSpec, env: gym.Env) -> Agent:
        return Agent(prepared)

    def replay(self, results_path: Path, plan: EvalPlan, seed: int) -> str:
        return f"pct run {results_path / SPEC_COPY} --seed {seed}"


@dataclass(frozen=True)
class ReorganisingKind(HierarchyKind):
    """The spec's PCT hierarchy, reorganising while it plays."""

    name: str = REORGANISING
    summary: str = "the spec's hierarchy reorganising while it plays (its reorganisation:)"

    def build(self, prepared: CheckedSpec, env: gym.Env) -> ReorganisingAgent:
        return ReorganisingAgent(prepared)

    def replay(self, results_path: Path, plan: EvalPlan, seed: int) -> str:
        return (f"pct eval --agent {REORGANISING} {results_path / SPEC_COPY} --protocol spec "
                f"--episodes 1 --seed {seed} --out NEW_DIR")


@dataclass(frozen=True)
class RandomKind:
    """Uniformly random actions (no spec, no plugin: only the environment)."""

    name: str = RANDOM
    summary: str = "uniformly random actions over the environment's action set, seeded per episode"

    def prepare(self, plan: EvalPlan, registry: PluginRegistry) -> None:
        return None

    def env_spec(self, prepared: None, plan: EvalPlan) -> EnvSpec:
        return EnvSpec.model_validate(plan.spec_data["env"])

    def build(self, prepared: None, env: gym.Env) -> RandomAgent:
        return RandomAgent(int(env.action_space.n))

    def replay(self, results_path: Path, plan: EvalPlan, seed: int) -> str:
        max_frames = f" --max-frames {plan.max_frames}" if plan.max_frames else ""
        return (f"pct eval --agent random {plan.spec_file} --protocol {plan.protocol} "
                f"--episodes 1 --seed {seed}{max_frames} --out NEW_DIR")


AGENT_KINDS: dict[str, AgentKind] = {kind.name: kind for kind in (HierarchyKind(), RandomKind(),
                                                                   ReorganisingKind())}
"""Every kind of agent, by the name ``pct eval --agent`` takes."""


def agent_kind(name: str) -> AgentKind:
    return AGENT_KINDS[name]
