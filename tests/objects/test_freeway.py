"""Freeway's shipped hierarchy waits for the cars instead of walking into them (real emulator).

The RAM is the oracle here only (the agent sees pixels): ``193 - ram[14]`` is the chicken's top
row. A car that hits the chicken pushes it down several rows over a few frames while UP is held;
a crossing puts it back at the bottom (row 187) at once. The same check on a chicken that always
walks up sees it pushed back, so the check can fail.
"""

from __future__ import annotations

from support import HIERARCHIES

from pct_core.control.agent import Agent
from pct_core.play.envs import make_env
from pct_core.spec.check import load_checked_spec

FRAMES = 2000
"""About eight crossings at frameskip 1 (the game lasts 8,192 frames)."""


def _play(choose) -> tuple[float, int, int]:
    """Play ``FRAMES`` frames of the shipped spec's env on seed 100 with ``choose(frame) ->
    action``; return the score, the pushes (rows the chicken went down without pressing DOWN,
    not counting the jump back after a crossing) and the steps it pressed NOOP."""
    checked = load_checked_spec(HIERARCHIES / "freeway.yaml")
    env = make_env(checked.spec.env)
    meanings = env.unwrapped.get_action_meanings()
    frame, _ = env.reset(seed=100)
    ram = env.unwrapped.ale.getRAM
    top = 193 - int(ram()[14])
    score, pushed, waits = 0.0, 0, 0
    for _ in range(FRAMES):
        action = choose(frame)
        frame, reward, terminated, truncated, _ = env.step(action)
        score += float(reward)
        new_top = 193 - int(ram()[14])
        if meanings[action] != "DOWN" and 0 < new_top - top < 20:
            pushed += new_top - top
        waits += meanings[action] == "NOOP"
        top = new_top
        if terminated or truncated:
            break
    env.close()
    return score, pushed, waits


def test_the_chicken_crosses_without_being_hit_and_waits_for_cars():
    agent = Agent(load_checked_spec(HIERARCHIES / "freeway.yaml"))
    started = []

    def choose(frame):
        if not started:
            agent.reset(frame, 100)
            started.append(True)
        return agent.act(frame)

    score, pushed, waits = _play(choose)
    assert pushed == 0
    assert waits > 0  # it does not simply walk up
    assert score >= 8


def test_a_chicken_that_always_walks_up_is_pushed_back():
    score, pushed, waits = _play(lambda frame: 1)  # UP
    assert pushed > 0 and waits == 0
    assert score < 8
