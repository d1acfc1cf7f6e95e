"""A perceiver's wrong values stop the episode with one line naming the perception and signal.

The agent runs on the real emulator with the in-test ``dict`` perception, whose
values the test sets; the first step that perceives a bad value fails.
"""

from __future__ import annotations

import math

import pytest
from fixtures import checked

from pct_core.binding.envs import make_env
from pct_core.errors import EpisodeError
from pct_core.play.agent import Agent
from pct_core.play.runner import run_episode
from pct_core.spec.model import EnvSpec

BODY = """\
units:
  follow: {perception: {signals: {a: 1.0}}}
actuator: {positive: RIGHT, negative: LEFT}
"""


@pytest.fixture
def agent(tmp_path) -> Agent:
    return Agent(checked(tmp_path, BODY))


@pytest.fixture(scope="module")
def env():
    environment = make_env(EnvSpec(id="BreakoutNoFrameskip-v4"))
    yield environment
    environment.close()


def play_with(env, agent: Agent, values) -> str:
    original = agent.perceiver.perceive
    agent.perceiver.perceive = lambda frame: values if not isinstance(values, dict) else {
        **original(frame), **values}
    with pytest.raises(EpisodeError) as caught:
        run_episode(env, agent, 0, max_frames=200)
    return str(caught.value)


@pytest.mark.parametrize("value, message", [
    (math.nan, "perception 'dict' returned nan for signal 'b' (signals must be finite numbers)"),
    (math.inf, "perception 'dict' returned inf for signal 'b'"),
    (-math.inf, "perception 'dict' returned -inf for signal 'b'"),
    ("0.5", "perception 'dict' returned str '0.5' for signal 'b', not a number"),
    (None, "perception 'dict' returned NoneType None for signal 'b', not a number"),
])
def test_a_bad_signal_value_fails_the_episode_naming_it(value, message, env, agent):
    # 'b' is declared but no unit reads it: the perceiver broke its promise all the same
    text = play_with(env, agent, {"b": value})
    assert text.startswith("episode with seed 0 failed at step 0: PerceptionError: ")
    assert message in text and "\n" not in text


def test_a_missing_declared_signal_fails_the_episode(env, agent):
    agent.perceiver.perceive = lambda frame: {"a": 0.0, "go": 0.0}
    with pytest.raises(EpisodeError, match="perception 'dict' did not return its declared "
                       "signal 'b'"):
        run_episode(env, agent, 0, max_frames=200)


def test_not_a_dict_fails_the_episode(env, agent):
    text = play_with(env, agent, [1.0, 2.0])
    assert "perception 'dict' returned list, not a dict of signal values" in text


def test_finite_values_play_on(env, agent):
    agent.perceiver.values.update(a=1e308, b=1e308)  # their sum overflows; each is finite
    result = run_episode(env, agent, 0, max_frames=200)
    assert result.frames >= 200
