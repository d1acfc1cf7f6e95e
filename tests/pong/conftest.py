"""Recorded runs of the real emulator shared by the Pong tests (see pong_support.py)."""

from __future__ import annotations

import pytest
from pong_support import Record, record_run


@pytest.fixture(scope="session")
def fs1_run() -> Record:
    """6000 frames of PongNoFrameskip-v4 (about 25 returns)."""
    return record_run("PongNoFrameskip-v4", 6000)


@pytest.fixture(scope="session")
def fs4_run() -> Record:
    """ALE/Pong-v5: frameskip 4 and sticky actions (p = 0.25), 1500 steps."""
    return record_run("ALE/Pong-v5", 1500, seed=3)


@pytest.fixture(scope="session")
def random_game() -> Record:
    """ALE/Pong-v5 played by random presses to game over (the opponent's score runs to 21)."""
    return record_run("ALE/Pong-v5", 20000, seed=1, random_play=True)
