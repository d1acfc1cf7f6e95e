"""`pct_core.load`: a shipped hierarchy in a plain gymnasium loop plays what `pct run` plays."""

from __future__ import annotations

import gymnasium as gym
import pytest
from support import HIERARCHIES

import pct_core
from pct_core.binding.check import load_checked_spec
from pct_core.binding.envs import make_env, register_ale
from pct_core.errors import UsageError
from pct_core.play.agent import Agent
from pct_core.play.runner import run_episode

FRAMES = 3000


def _plain_loop(agent: pct_core.front.LoadedAgent, env: gym.Env, seed: int) -> tuple[float, int]:
    """The loop a user writes: no pctagent code but the agent's reset and act."""
    obs, info = env.reset(seed=seed)
    agent.reset(obs, seed=seed)
    score, frames, done = 0.0, 0, False
    while not done and frames < FRAMES:
        obs, reward, terminated, truncated, info = env.step(agent.act(obs))
        score += float(reward)
        frames = info["episode_frame_number"]
        done = terminated or truncated
    return score, frames


@pytest.mark.parametrize("name", ["kaboom-objects.yaml", "pong-v5.yaml"])
def test_a_plain_gymnasium_loop_plays_the_same_game_as_pct_run(name):
    spec = HIERARCHIES / name
    agent = pct_core.load(spec)
    register_ale()
    env = gym.make(agent.env_id, **agent.env_kwargs)  # the user's own env of the same id
    try:
        plain = _plain_loop(agent, env, seed=3)
    finally:
        env.close()
    checked = load_checked_spec(spec)
    ours = make_env(checked.spec.env)
    try:
        played = run_episode(ours, Agent(checked), 3, max_frames=FRAMES)
    finally:
        ours.close()
    assert plain == (played.score, played.frames)
    assert agent.signals  # the perceiver's last signals, by name


def test_load_for_a_protocol_plays_its_environment_and_checks_the_fit():
    agent = pct_core.load(HIERARCHIES / "pong-v5.yaml", protocol="machado")
    assert agent.env_id == "ALE/Pong-v5" and agent.env_kwargs["full_action_space"] is True
    env = agent.make_env()
    try:
        assert env.action_space.n == 18
    finally:
        env.close()
    with pytest.raises(UsageError, match="is written for frameskip 4"):
        pct_core.load(HIERARCHIES / "pong-v5.yaml", protocol="paper")
    with pytest.raises(UsageError, match="unknown protocol 'nope' \\(allowed: machado, paper"):
        pct_core.load(HIERARCHIES / "pong-v5.yaml", protocol="nope")
