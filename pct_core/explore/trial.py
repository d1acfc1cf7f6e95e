"""A trial game of a suggested YAML: how ``pct explore`` picks among its candidates.

The candidate is written to a file, checked like ``pct validate`` does and played
with the real agent on the real emulator (seed 0, no no-op start) to game over or
a cap of emulator frames; its score is the game's reward in that time, and whether
the game ended says if that score is final (:class:`Played`). A game that showed only
a few different screens in its last ``STILL`` steps was waiting for something
the candidate never pressed (a serve): it is ``stalled``.
"""

from __future__ import annotations

import tempfile
from collections import deque
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from pct_core.binding.check import load_checked_spec
from pct_core.binding.envs import make_env
from pct_core.play.agent import Agent
from pct_core.play.runner import run_episode


STILL = 600
"""The last agent steps of a trial (10 s) looked at for a game that waits."""


@dataclass(frozen=True)
class Played:
    """One trial game: its score, whether the game was over before the cap, and whether it
    ended waiting (a few screens repeated: a game waiting for a button)."""

    score: float
    ended: bool
    frames: int
    stalled: bool = False


class StillScreen:
    """A step observer keeping the last ``STILL`` screens (their hashes): a game that waits
    shows a few screens again and again (a ball bounced before a serve), one that is played
    ever new ones."""

    def __init__(self) -> None:
        self.seen: deque[int] = deque(maxlen=STILL)

    def __call__(self, step: int, frame: np.ndarray, action: int, reward: float,
                 info: dict[str, Any], agent: Any) -> None:
        self.seen.append(hash(frame.tobytes()))

    def waiting(self) -> bool:
        """``STILL`` steps seen, among them at most ``STILL // 10`` different screens."""
        return len(self.seen) == STILL and len(set(self.seen)) <= STILL // 10


def trial_score(yaml_text: str, frames: int, seed: int = 0) -> Played:
    """``yaml_text`` played for one game of at most ``frames`` emulator frames."""
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "candidate.yaml"
        path.write_text(yaml_text, encoding="utf-8")
        checked = load_checked_spec(path)
    env = make_env(checked.spec.env)
    screen = StillScreen()
    try:
        result = run_episode(env, Agent(checked), seed, max_frames=frames, observer=screen)
    finally:
        env.close()
    ended = result.terminated or (result.truncated and result.frames < frames)
    return Played(result.score, ended, result.frames, not ended and screen.waiting())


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
