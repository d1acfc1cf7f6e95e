"""A short trial game of a suggested YAML: how ``pct explore`` picks among its candidates.

The candidate is written to a file, checked like ``pct validate`` does and played
with the real agent on the real emulator (seed 0, no no-op start) for a few
thousand frames; its score is the game's reward in that time.
"""

from __future__ import annotations

import tempfile
from pathlib import Path

from pct_core.control.agent import Agent
from pct_core.play.envs import make_env
from pct_core.play.runner import run_episode
from pct_core.spec.check import load_checked_spec


def trial_score(yaml_text: str, frames: int, seed: int = 0) -> float:
    """The score of ``yaml_text`` in one game of at most ``frames`` emulator frames."""
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "candidate.yaml"
        path.write_text(yaml_text, encoding="utf-8")
        checked = load_checked_spec(path)
    env = make_env(checked.spec.env)
    try:
        return run_episode(env, Agent(checked), seed, max_frames=frames).score
    finally:
        env.close()


def trial(frames: int, seed: int = 0):
    """A :data:`pct_core.explore.suggest.Trial` playing ``frames`` frames from ``seed``."""
    return lambda text: trial_score(text, frames, seed)
