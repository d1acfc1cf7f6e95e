"""The shipped Pong hierarchy on the real emulator: it returns the ball and scores."""

from __future__ import annotations

import re

from support import HIERARCHIES, pct_inprocess

from pct_core.binding.check import load_checked_spec
from pct_core.binding.envs import make_env
from pct_core.play.agent import Agent
from pct_core.play.runner import run_episode

EPISODE = re.compile(r"episode 1: seed (\d+)  score (-?\d+)  frames (\d+)")


def test_pct_run_plays_pong_and_scores():
    result = pct_inprocess("run", str(HIERARCHIES / "pong.yaml"), "--max-frames", "3000",
                           "--noop-max", "30", "--seed", "5")
    assert result.returncode == 0, result.stderr
    match = EPISODE.search(result.stdout)
    assert match, result.stdout
    # Scoring needs returning the ball past the opponent: the agent returns it.
    assert int(match.group(2)) >= 1, result.stdout


def test_the_agent_returns_the_ball_and_the_serve_needs_no_button():
    checked = load_checked_spec(HIERARCHIES / "pong.yaml")
    env = make_env(checked.spec.env)
    agent = Agent(checked)
    hits, fires, last_vx = [0], [0], [0.0]
    fire = env.unwrapped.get_action_meanings().index("FIRE")

    def observe(step, frame, action, reward, info, agent):
        s = agent.signals
        if last_vx[0] > 0 and s["ball_vx"] < 0 and s["ball_x"] > 120:
            hits[0] += 1  # the ball turned back at our paddle
        last_vx[0] = s["ball_vx"]
        fires[0] += action == fire

    result = run_episode(env, agent, seed=0, max_frames=3000, observer=observe)
    env.close()
    assert hits[0] >= 3
    assert result.score >= 1
    assert fires[0] == 0
