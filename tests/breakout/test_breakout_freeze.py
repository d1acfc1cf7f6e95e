"""The Breakout freeze of ale-py 0.12: at episode frame 65,536 the ball vanishes for good.

After it FIRE no longer serves, so an episode would run on to the 108,000-frame
cap scoring nothing; the episode loop ends it there as ``frozen``. The scripted
player (it reads the RAM, which only tests may do) waits without serving until
frame 64,000, then serves and follows the ball, so bricks fall shortly before
the freeze; the score recorded must be the one the game holds (the BCD score in
RAM[76], RAM[77]) at the last step before the freeze.

The 63,900 frames of waiting are restored from a saved state (tests/freeze_states.py): the
test plays the serve, the bricks and the freeze through the episode loop.
"""

from __future__ import annotations

import numpy as np
from freeze_states import Saved, reach
from support import RamPlayer

from pct_core.binding.envs import make_env
from pct_core.games import game_facts
from pct_core.play.runner import FROZEN, end_reason, play
from pct_core.spec.model import EnvSpec

NOOP, FIRE, RIGHT, LEFT = 0, 1, 2, 3
SERVE_FROM = 64_000
ENV = EnvSpec(id="BreakoutNoFrameskip-v4", kwargs={"obs_type": "grayscale"})
SAVED = Saved("breakout-63900", ENV.id, SERVE_FROM - 100)


def bcd(byte: int) -> int:
    return (byte >> 4) * 10 + (byte & 0x0F)


def ram_score(ram: np.ndarray) -> int:
    return bcd(int(ram[76])) * 100 + bcd(int(ram[77]))


class LateServer(RamPlayer):
    """NOOP until SERVE_FROM, then serve whenever the ball is gone and follow it."""

    def choose(self, ram: np.ndarray) -> int:
        if self.ale.getEpisodeFrameNumber() < SERVE_FROM:
            return NOOP
        if ram[101] == 0:
            return FIRE if self.step % 2 else NOOP
        ball_x, paddle_centre = int(ram[99]) - 49, int(ram[72]) - 47 + 8
        if ball_x < paddle_centre - 2:
            return LEFT
        return RIGHT if ball_x > paddle_centre + 2 else NOOP


PLAYER = LateServer


def test_breakout_ends_frozen_at_frame_65536_with_the_score_the_game_holds():
    env = make_env(ENV)
    ale = env.unwrapped.ale
    last = {}

    def watch(step, frame, action, reward, info, agent) -> None:
        last["score"], last["frame"] = ram_score(ale.getRAM()), info["episode_frame_number"]

    try:
        player = PLAYER(env)
        state = reach(env, player, SAVED)
        assert state.score == ram_score(ale.getRAM()) == 0  # not served yet
        play(env, player, state, observer=watch)  # the freeze rule of the env's game
    finally:
        env.close()
    assert end_reason(state.terminated, state.truncated, state.frozen) == FROZEN
    assert state.frozen and not (state.terminated or state.truncated)
    assert state.frame_number == game_facts("Breakout").freeze_frame == 65_536
    assert last["frame"] == 65_535
    assert state.score == last["score"] > 0
