"""The shipped Breakout agent plays: a short real episode through `pct run`, against random play."""

from __future__ import annotations

import re

import gymnasium as gym
import numpy as np
from support import HIERARCHIES, pct_inprocess

FRAMES = 3000
EPISODE = re.compile(r"episode 1: seed (\d+)  score (\d+)  frames (\d+)  lives lost (\d+)")


def random_score(frames: int, seed: int) -> float:
    """What uniformly random actions (FIRE included) score in the same number of frames."""
    import ale_py

    gym.register_envs(ale_py)
    env = gym.make("BreakoutNoFrameskip-v4", obs_type="grayscale")
    env.reset(seed=seed)
    rng = np.random.default_rng(seed)
    score = 0.0
    for _ in range(frames):
        _, reward, terminated, truncated, _ = env.step(int(rng.integers(env.action_space.n)))
        score += float(reward)
        if terminated or truncated:
            break
    env.close()
    return score


def test_a_short_episode_clears_bricks_and_keeps_the_ball():
    result = pct_inprocess("run", str(HIERARCHIES / "breakout.yaml"), "--max-frames", str(FRAMES),
                           "--noop-max", "30", "--seed", "3")
    assert result.returncode == 0, result.stderr
    match = EPISODE.search(result.stdout)
    assert match, result.stdout
    score, frames, lives_lost = int(match.group(2)), int(match.group(3)), int(match.group(4))
    assert frames == FRAMES
    baseline = max(random_score(FRAMES, seed) for seed in range(3))
    # Loose on purpose (not a benchmark): the agent launches the ball and returns it, so it
    # clears many more bricks than random play, which rarely hits one in 3000 frames.
    assert score >= baseline + 10, (score, baseline, result.stdout)
    assert lives_lost == 0, result.stdout
