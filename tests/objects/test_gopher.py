"""The shipped Gopher hierarchy on the real emulator: it sees the farmer and the gopher, runs
after the gopher, swings the shovel and scores (a short game at frameskip 1)."""

from __future__ import annotations

from support import HIERARCHIES

from pct_core.control.agent import Agent
from pct_core.play.envs import make_env
from pct_core.spec.check import load_checked_spec

SPEC = HIERARCHIES / "gopher.yaml"


def test_the_farmer_follows_the_gopher_and_scores():
    checked = load_checked_spec(SPEC)
    env = make_env(checked.spec.env)
    meanings = env.unwrapped.get_action_meanings()
    agent = Agent(checked)
    frame, _ = env.reset(seed=100)
    agent.reset(frame)
    score, far, towards, seen, swings, steps = 0.0, 0, 0, 0, 0, 3000
    for step in range(steps):
        action = agent.act(frame)
        frame, reward, terminated, truncated, _ = env.step(action)
        score += reward
        s = agent.signals
        assert 96 <= s["farmer_y"] < 146 and 0 <= s["farmer_x"] < 160
        swings += "FIRE" in meanings[action]
        if step >= 400 and s["gopher_present"]:  # the game starts after about 200 frames
            seen += 1
            if abs(s["distance"]) > 8:  # far: the press is towards the gopher
                far += 1
                towards += meanings[action].startswith("RIGHT" if s["distance"] < 0 else "LEFT")
            assert 100 <= s["gopher_y"] < 200
        assert not (terminated or truncated)
    env.close()
    assert seen > 0.9 * (steps - 400)
    assert far > 0 and towards > 0.95 * far, (towards, far)  # it runs after the gopher
    assert 0.4 * steps <= swings <= 0.6 * steps  # the shovel every other frame
    assert score >= 100  # holes filled (20 each) or the gopher bonked (100)
