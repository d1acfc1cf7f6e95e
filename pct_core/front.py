"""The front door for Python users: a shipped hierarchy as an agent in your own gymnasium loop.

    import pct_core

    agent = pct_core.load("hierarchies/pong-v5.yaml")            # or protocol="machado"
    env = agent.make_env()                                         # or your own env of that id
    obs, info = env.reset(seed=0)
    agent.reset(obs, seed=0)
    done = False
    while not done:
        obs, reward, terminated, truncated, info = env.step(agent.act(obs))
        done = terminated or truncated

``agent.act(obs)`` takes the environment's own observation (the frame the spec's
``env.kwargs.obs_type`` asks for) and returns an action index of that environment. Nothing
else is needed: the perception plugin, the control hierarchy and the actuator run inside.
``pct run`` plays the same loop (and adds the spec's no-op start, ``run.noop_max``), so the
same seed gives the same score.

Errors are the CLI's: :class:`~pct_core.errors.SpecError` for a bad spec (one line per
problem, ``file:line: key: message``), :class:`~pct_core.errors.UsageError` for a protocol
that does not fit.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from pct_core.binding.check import CheckedSpec
from pct_core.play.agent import Agent


class LoadedAgent:
    """A checked hierarchy and the agent that plays it, with the environment it is written for."""

    def __init__(self, checked: CheckedSpec) -> None:
        self.checked = checked
        self.agent = Agent(checked)

    @property
    def env_id(self) -> str:
        """The gymnasium id the agent plays (the protocol's, when one was given to :func:`load`)."""
        return self.checked.spec.env.id

    @property
    def env_kwargs(self) -> dict[str, Any]:
        """The keyword arguments for ``gymnasium.make(env_id, **env_kwargs)`` (plain values)."""
        from pct_core.binding.envs import env_kwargs

        return env_kwargs(self.checked.spec.env)

    def make_env(self, render_mode: str | None = None) -> Any:
        """A new gymnasium environment of the spec's id and kwargs (ALE registered first)."""
        from pct_core.binding.envs import make_env

        return make_env(self.checked.spec.env, render_mode=render_mode)

    def reset(self, obs: np.ndarray, seed: int | None = None) -> None:
        """Start an episode from its first observation (``seed`` seeds any random choice the
        hierarchy makes, e.g. ``ecoli`` units: give the episode's seed to replay it)."""
        self.agent.reset(obs, seed)

    def act(self, obs: np.ndarray) -> int:
        """The action (an index into the environment's action set) for this observation."""
        return self.agent.act(obs)

    @property
    def signals(self) -> dict[str, float]:
        """The perceiver's signals of the last step, by name."""
        return self.agent.signals


def load(spec: str | Path, *, protocol: str | None = None) -> LoadedAgent:
    """Load, check and build the hierarchy in ``spec``, for its own environment or, with
    ``protocol`` (``"paper"``, ``"machado"``), for that protocol's environment of its game."""
    from pct_core.plugins.registry import load_plugins

    registry = load_plugins()
    if protocol is None:
        from pct_core.binding.check import load_checked_spec

        return LoadedAgent(load_checked_spec(spec, registry))
    from pct_core.evaluation.fit import check_fit
    from pct_core.evaluation.plan import make_plan
    from pct_core.evaluation.protocols import PROTOCOLS
    from pct_core.spec.load import load_spec

    if protocol not in PROTOCOLS:
        from pct_core.errors import UsageError

        raise UsageError(f"unknown protocol {protocol!r} (allowed: {', '.join(sorted(PROTOCOLS))})")
    check_fit(str(spec), load_spec(spec).spec.env, PROTOCOLS[protocol])
    _, checked = make_plan(str(spec), protocol, registry=registry)
    return LoadedAgent(checked)
