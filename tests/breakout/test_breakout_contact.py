"""The catch chances (the look-ahead ``catch`` of breakout-v5.yaml) on the real emulator, with the RAM as the oracle.

* The paddle model (pct_perception.paddle_response) predicts where the game draws the paddle a
  step ahead, from the presses made and the positions seen.
* The agent reports every action it takes to the perceiver (``note_action``).
* In play, a ball met when the chance of the press made was high is returned, and the
  chances of the presses made foretell the share of balls returned.
"""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest
from pct_breakout.contact import press_of
from pct_breakout.perception import BreakoutParams, BreakoutPerceiver
from support import ROOT

from pct_core.api import EnvInfo
from pct_core.binding.check import load_checked_spec
from pct_core.binding.envs import make_env, register_ale
from pct_core.play.agent import Agent
from pct_perception.paddle_response import PaddleResponse

SPEC = ROOT / "hierarchies" / "breakout-v5.yaml"


def env_info(env: gym.Env) -> EnvInfo:
    return EnvInfo("ALE/Breakout-v5", tuple(env.observation_space.shape), "grayscale", 4,
                   tuple(env.unwrapped.get_action_meanings()))


def test_the_paddle_model_foretells_the_drawn_paddle_a_step_ahead() -> None:
    """Without sticky actions the model is deterministic: one path, compared with the paddle
    the perceiver then finds (presses drawn at random, turned back near the walls)."""
    register_ale()
    env = gym.make("ALE/Breakout-v5", obs_type="grayscale", full_action_space=True,
                   repeat_action_probability=0.0)
    frame, _ = env.reset(seed=3)
    meanings = env.unwrapped.get_action_meanings()
    actions = {p: meanings.index(m) for p, m in ((0, "NOOP"), (1, "RIGHT"), (-1, "LEFT"))}
    params = BreakoutParams(catch_chances=True)
    perceiver = BreakoutPerceiver(params, env_info(env))
    perceiver.reset(frame)
    model = PaddleResponse(params.paddle_step_px, params.paddle_follow, 4, sticky=0.0)
    rng = np.random.default_rng(0)
    done: list[int] = []
    seen = [perceiver.perceive(frame)["paddle_x"]]
    errors = []
    for step in range(300):
        x = seen[-1]
        press = 1 if x < 40 else -1 if x > 120 else int(rng.integers(-1, 2))
        if len(done) >= 8 and 30 < x < 130:
            (path, p), = model.paths(done[-8:], seen[-9:], [press])
        else:
            path = None
        perceiver.note_action(actions[press])
        frame, *_ = env.step(actions[press])
        done.append(press)
        seen.append(perceiver.perceive(frame)["paddle_x"])
        if path is not None:
            errors.append(seen[-1] - path[-1])
    env.close()
    errors = np.abs(np.array(errors))
    assert len(errors) > 150
    assert float(np.mean(errors)) < 1.0, np.round(errors, 1)
    assert float(np.mean(errors <= 3.0)) > 0.95, np.round(errors, 1)


def test_the_agent_reports_each_action_it_takes() -> None:
    checked = load_checked_spec(SPEC)
    env = make_env(checked.spec.env)
    agent = Agent(checked)
    meanings = env.unwrapped.get_action_meanings()
    frame, _ = env.reset(seed=5)
    agent.reset(frame, 5)
    history = agent.perceiver.history
    presses = []
    for _ in range(120):
        action = agent.act(frame)
        assert history.noted == press_of(meanings[action])
        presses.append(history.noted)
        frame, *_ = env.step(action)
    agent.act(frame)  # this frame's perception books the last step's press
    env.close()
    assert list(history.done) == presses[-len(history.done):]
    assert {1, -1} <= set(presses)  # it moved both ways


@pytest.fixture(scope="module")
def contacts() -> list[tuple[list[float], int, bool]]:
    """Each step with contact_near of 1500 steps of play: (chances rest/right/left, the press
    made, whether the ball was returned), the outcome from the RAM."""
    checked = load_checked_spec(SPEC)
    env = make_env(checked.spec.env)
    agent = Agent(checked)
    ale = env.unwrapped.ale
    meanings = env.unwrapped.get_action_meanings()
    frame, _ = env.reset(seed=11)
    agent.reset(frame, 11)
    pending: list[tuple[list[float], int]] = []
    out = []
    lives = ale.lives()
    last_y = 0
    for _ in range(1500):
        action = agent.act(frame)
        s = agent.signals
        if s["catch.active"] == 1.0:
            pending.append(([s["catch.rest"], s["catch.right"], s["catch.left"]],
                            press_of(meanings[action])))
        frame, _, terminated, truncated, _ = env.step(action)
        y = int(ale.getRAM()[101]) + 9
        lost = ale.lives() < lives
        returned = pending and y < last_y and last_y > 180
        if lost or returned:
            out += [(chances, press, not lost) for chances, press in pending]
            pending = []
        lives, last_y = ale.lives(), y
        if terminated or truncated:
            break
    env.close()
    return out


def test_the_chances_are_probabilities_and_only_near_contact(contacts) -> None:
    assert len(contacts) > 40
    for chances, _, _ in contacts:
        assert all(0.0 <= c <= 1.0 for c in chances)


def test_a_sure_press_returns_the_ball_and_the_chances_are_calibrated(contacts) -> None:
    index = {0: 0, 1: 1, -1: 2}
    sure = [returned for chances, press, returned in contacts if chances[index[press]] >= 0.95]
    assert len(sure) > 30
    assert np.mean(sure) > 0.95
    foretold = np.mean([chances[index[press]] for chances, press, _ in contacts])
    assert abs(foretold - np.mean([returned for *_, returned in contacts])) < 0.1


@pytest.mark.parametrize("env_id, sticky", [("ALE/Breakout-v5", 0.25),
                                            ("BreakoutNoFrameskip-v4", 0.0)])
def test_the_model_takes_the_environments_sticky_probability(env_id: str, sticky: float) -> None:
    from pct_core.binding.envs import describe_env

    register_ale()
    env = gym.make(env_id, obs_type="grayscale")
    info = describe_env(env, env_id)
    env.close()
    assert info.repeat_action_probability == sticky
    perceiver = BreakoutPerceiver(BreakoutParams(catch_chances=True), info)
    assert perceiver.catch.model.response.sticky == sticky
    given = BreakoutPerceiver(BreakoutParams(catch_chances=True, sticky_probability=0.1), info)
    assert given.catch.model.response.sticky == 0.1
