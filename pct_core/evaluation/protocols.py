"""Evaluation protocols: which environment, start and end rules an evaluation plays under.

A protocol maps the spec's game (derived from its env id) to the environment
the protocol prescribes and overrides the settings the protocol fixes; the
observation type and the game mode/difficulty are kept from the spec. See
docs/protocols.md.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import gymnasium as gym

from pct_core.binding.envs import register_ale
from pct_core.errors import UsageError
from pct_core.games import game_of
from pct_core.spec.model import EnvKwargs, EnvSpec, HierarchySpec

FRAME_CAP = 108_000
"""Emulator frames per episode (30 minutes of play at 60 Hz), in every protocol's environment."""


@dataclass(frozen=True)
class Protocol:
    """How an evaluation sets up the environment and the episode starts."""

    name: str
    summary: str
    noop_max: int | None
    """Random no-op steps (0..noop_max) at each start; None: the spec's ``run.noop_max``."""
    kwargs: dict[str, Any] | None
    """Environment settings the protocol fixes; None: the spec's environment unchanged."""
    prefer_v4: bool = False
    """Use ``<Game>NoFrameskip-v4`` when the game has one, else ``ALE/<Game>-v5``."""
    published_as: tuple[str, ...] = ()
    """The ``protocol_id`` values of published figures measured like this (published.yaml):
    the rows ``pct report`` puts first, beside a run of this protocol."""


PROTOCOLS: dict[str, Protocol] = {
    "paper": Protocol(
        "paper", "Gulrez & Mansell 2021: <Game>NoFrameskip-v4 (frameskip 1, no sticky actions, "
        "minimal action set), 0-30 random no-op frames at each start",
        noop_max=30, prefer_v4=True, published_as=("pct_paper",),
        kwargs={"frameskip": 1, "repeat_action_probability": 0.0, "full_action_space": False,
                "max_num_frames_per_episode": FRAME_CAP}),
    "machado": Protocol(
        "machado", "Machado et al. 2018: ALE/<Game>-v5 (frameskip 4, sticky actions 0.25, all 18 "
        "actions), episodes end at game over or 108,000 frames, no no-op starts",
        noop_max=0, published_as=("sticky_actions",),
        kwargs={"frameskip": 4, "repeat_action_probability": 0.25, "full_action_space": True,
                "max_num_frames_per_episode": FRAME_CAP}),
    "spec": Protocol(
        "spec", "exactly the environment the spec names, with the spec's run.noop_max",
        noop_max=None, kwargs=None),
}


def _registered(env_id: str) -> bool:
    register_ale()
    return env_id in gym.registry


def protocol_env(spec: HierarchySpec, protocol: Protocol) -> EnvSpec:
    """The environment ``protocol`` plays ``spec``'s game in."""
    return protocol_env_of(spec.env, protocol)


def protocol_env_of(env: EnvSpec, protocol: Protocol,
                    keep: tuple[str, ...] = ("obs_type", "mode", "difficulty")) -> EnvSpec:
    """The environment ``protocol`` plays ``env``'s game in, keeping ``env``'s ``keep`` settings."""
    if protocol.kwargs is None:
        return env
    game = game_of(env.id)
    v4, v5 = f"{game}NoFrameskip-v4", f"ALE/{game}-v5"
    if protocol.prefer_v4 and _registered(v4):
        env_id = v4
    elif _registered(v5):
        env_id = v5
    else:
        raise UsageError(f"protocol {protocol.name!r}: no environment for game {game!r} "
                         f"(neither {v4} nor {v5} is registered)")
    kept = env.kwargs.model_dump(include=set(keep), exclude_none=True)
    return EnvSpec(id=env_id, kwargs=EnvKwargs(**{**kept, **protocol.kwargs}))


def protocol_noop_max(spec: HierarchySpec, protocol: Protocol) -> int:
    return spec.run.noop_max if protocol.noop_max is None else protocol.noop_max
