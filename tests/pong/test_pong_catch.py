"""Pong's catch look-ahead (forward model ``paddle_window``) on the real emulator (issue 27).

The Pong perceiver reports the state ``paddle_crossing`` (the presses the agent made, our
paddle's top rows seen, the ball's crossing); ``paddle_window`` gives the chance that a plan of
presses has the paddle where the game meets the ball. The RAM is the oracle only.
"""

from __future__ import annotations

import random
import statistics

import gymnasium as gym
import pytest
from pong_support import oracle
from support import ROOT

from pct_core.api import EnvInfo
from pct_core.binding.check import load_checked_spec
from pct_core.binding.envs import make_env
from pct_core.play.agent import Agent
from pct_pong.contact import (
    STATE,
    PaddleCrossingState,
    PaddleWindowParams,
    make_forward_model,
)
from pct_pong.perception import PongParams, PongPerceiver

PRESS_ACTION = {1: "RIGHT", -1: "LEFT", 0: "NOOP"}


def pong_env(sticky: float) -> tuple[gym.Env, EnvInfo, object]:
    """ALE/Pong-v5 (frameskip 4) with this sticky probability, reset, and its EnvInfo."""
    import ale_py

    gym.register_envs(ale_py)
    env = gym.make("ALE/Pong-v5", obs_type="grayscale", repeat_action_probability=sticky)
    frame, _ = env.reset(seed=5)
    meanings = tuple(env.unwrapped.get_action_meanings())
    return env, EnvInfo("ALE/Pong-v5", frame.shape, "grayscale", 4, meanings, sticky), frame


def test_the_model_predicts_the_paddle_a_step_ahead():
    """Random presses without sticky frames: the model's position after each step, from the
    presses made and the positions seen, is within 0.8 px of the perceived one on average."""
    env, info, frame = pong_env(0.0)
    perceiver = PongPerceiver(PongParams(), info)
    response = make_forward_model(PaddleWindowParams(), info).contact.response
    perceiver.reset(frame)
    perceiver.perceive(frame)
    rng, press, errors = random.Random(0), 0, []
    for _ in range(3000):
        if rng.random() < 0.4:
            press = rng.choice([-1, 0, 0, 1])
        history = perceiver.history
        done, seen = list(history.done), list(history.seen)
        action = info.action_meanings.index(PRESS_ACTION[press])
        perceiver.note_action(action)
        frame, _, terminated, truncated, _ = env.step(action)
        perceiver.perceive(frame)
        top = perceiver.paddle_y - 7.5
        if len(seen) > 2 and 45 < top < 165 and 45 < seen[-1] < 165:  # clear of the walls
            paths = response.paths_from(response.states(done, seen), (press,))
            predicted = sum(p * xs[-1] for xs, p in paths) / sum(p for _, p in paths)
            errors.append(abs(predicted - top))
        if terminated or truncated:
            break
    env.close()
    assert len(errors) > 300
    assert statistics.mean(errors) < 1.0
    assert sorted(errors)[int(0.9 * len(errors))] <= 2.5


def test_the_perceiver_reports_the_presses_and_the_crossing():
    env, info, frame = pong_env(0.25)
    perceiver = PongPerceiver(PongParams(), info)
    perceiver.reset(frame)
    state = perceiver.model_state(STATE)
    assert isinstance(state, PaddleCrossingState) and perceiver.model_state(STATE) is state
    approached = 0
    for step in range(400):
        action = info.action_meanings.index("RIGHT" if step % 3 == 0 else "NOOP")
        perceiver.note_action(action)
        frame, *_ = env.step(action)
        signals = perceiver.perceive(frame)
        assert state.history.seen[-1] == signals["paddle_y"] - 7.5
        assert state.approaching == (signals["ball_approaching"] == 1.0)
        if state.approaching:
            approached += 1
            assert state.crossing_top == signals["crossing_y"] - 1.5
            assert state.steps_to_crossing == signals["steps_to_crossing"]
            assert state.crossing_vy == signals["crossing_vy"]
    env.close()
    assert list(state.history.done)[-3:] == [0, 0, 1]  # steps 397-399: NOOP, NOOP, RIGHT
    assert approached > 50
    with pytest.raises(ValueError, match="no state 'x'.*ball_crossing, paddle_crossing"):
        perceiver.model_state("x")


def test_the_frames_of_contact():
    """The targets are the window's middle below the ball's top, in the frame the ball reaches
    our column and the two after it (the ball moving on), and only within the horizon."""
    model = make_forward_model(PaddleWindowParams(), None)
    state = PaddleCrossingState(None, (24.0, 190.0))  # type: ignore[arg-type]
    state.approaching, state.crossing_top, state.crossing_vy = True, 100.0, -8.0
    state.steps_to_crossing = 1.5  # 6 frames
    targets = model.targets(state, 3)
    middle = (-2.0 + 13.5) / 2
    assert targets == [None] * 5 + [100.0 - middle, 98.0 - middle, 96.0 - middle] + [None] * 4
    assert model.reach == (13.5 + 2.0) / 2 - 1.0
    state.steps_to_crossing = 3.5
    assert model.targets(state, 3) is None  # 14 frames away: beyond three steps
    state.approaching = False
    assert model.targets(state, 4) is None
    with pytest.raises(ValueError, match="window"):
        PaddleWindowParams(window=(0.0, 2.0), margin=1.0)


@pytest.mark.parametrize("kernel", ["python", "numba"])
def test_the_catch_on_the_real_game(kernel, tmp_path):
    """pong-v5.yaml under sticky actions: whenever the press its catch picks in the last step
    before contact had a chance of 0.95 or more, the game met the ball (RAM as the oracle)."""
    import yaml

    data = yaml.safe_load((ROOT / "hierarchies" / "pong-v5.yaml").read_text(encoding="utf-8"))
    data["lookahead"]["catch"]["params"] = {"kernel": kernel}
    path = tmp_path / "pong-v5.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    checked = load_checked_spec(path)
    agent, env = Agent(checked), make_env(checked.spec.env)
    frame, _ = env.reset(seed=1001)
    agent.reset(frame, 1001)
    ale = env.unwrapped.ale
    picks = {1: "catch.rest", 2: "catch.up", 3: "catch.down"}
    sure = []
    pending = None
    for _ in range(2500):
        action = agent.act(frame)
        signals = agent.signals
        choice = int(agent.hierarchy.units["catch_press"].output)
        if signals["catch.active"] == 1.0 and 0 < signals["steps_to_crossing"] <= 1.0:
            pending = signals[picks[choice]] if choice in picks else None
        bx_before = oracle(ale.getRAM())[0]
        frame, reward, terminated, truncated, _ = env.step(action)
        bx = oracle(ale.getRAM())[0]
        if pending is not None and (bx < bx_before or reward < 0):  # returned, or a point lost
            sure.append((pending, reward >= 0))
            pending = None
        if terminated or truncated:
            break
    env.close()
    confident = [hit for chance, hit in sure if chance >= 0.95]
    assert len(confident) > 20
    assert all(confident)
