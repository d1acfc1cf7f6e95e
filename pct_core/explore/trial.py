"""A trial game of a suggested YAML: how ``pct explore`` picks among its candidates.

The candidate is written to a file, checked like ``pct validate`` does and played
with the real agent on the real emulator (seed 0, no no-op start) to game over or
a cap of emulator frames; its score is the game's reward in that time, and whether
the game ended says if that score is final (:class:`Played`).
"""

from __future__ import annotations

import tempfile
from dataclasses import dataclass
from pathlib import Path

from pct_core.control.agent import Agent
from pct_core.play.envs import make_env
from pct_core.play.runner import run_episode
from pct_core.spec.check import load_checked_spec


@dataclass(frozen=True)
class Played:
    """One trial game: its score and whether the game was over before the cap."""

    score: float
    ended: bool
    frames: int


def trial_score(yaml_text: str, frames: int, seed: int = 0) -> Played:
    """``yaml_text`` played for one game of at most ``frames`` emulator frames."""
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "candidate.yaml"
        path.write_text(yaml_text, encoding="utf-8")
        checked = load_checked_spec(path)
    env = make_env(checked.spec.env)
    try:
        result = run_episode(env, Agent(checked), seed, max_frames=frames)
    finally:
        env.close()
    return Played(result.score, result.terminated or (result.truncated and result.frames < frames),
                  result.frames)


@dataclass(frozen=True)
class TrialGame:
    """A :data:`pct_core.explore.suggest.Trial`: plays a YAML text from ``seed`` for at most
    the frames it is asked for (``frames`` the first time round)."""

    frames: int
    seed: int = 0

    def __call__(self, yaml_text: str, frames: int) -> Played:
        return trial_score(yaml_text, frames, self.seed)


def trial(frames: int, seed: int = 0) -> TrialGame:
    """A trial game of ``frames`` frames from ``seed``."""
    return TrialGame(frames, seed)
