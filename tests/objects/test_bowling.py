"""The shipped Bowling hierarchy on the real emulator: it releases every ball in step with the
last strike, and ends the game on an open tenth frame.

Whether a ball that reaches the pocket also knocks all ten pins depends on the emulator frame
mod 5 at its release (the pins fall differently; nothing on the screen shows it before they
do). The hierarchy counts frames (``episode_frame``) and presses FIRE so that each release
comes 80 frames (16 x 5) after the last one, one 16-frame slot later after a first ball that
left pins. The emulator's own frame number is the oracle here (tests may read the emulator).
"""

from __future__ import annotations

import pytest
from support import HIERARCHIES

import pct_core
from pct_core.play.runner import noop_count

SPEC = HIERARCHIES / "bowling.yaml"


def play(protocol: str, seed: int, noop_max: int) -> tuple[float, list[int]]:
    """One whole game: its score and the emulator frame number of every release."""
    agent = pct_core.load(SPEC, protocol=protocol)
    env = agent.make_env()
    try:
        ale = env.unwrapped.ale
        frame, _ = env.reset(seed=seed)
        for _ in range(noop_count(seed, noop_max)):
            frame, *_ = env.step(0)
        agent.reset(frame, seed=seed)
        released, releases, score, done = 0.0, [], 0.0, False
        while not done:
            frame, reward, terminated, truncated, _ = env.step(agent.act(frame))
            score += float(reward)
            done = terminated or truncated
            unit = agent.agent.hierarchy.units["released"].output
            if unit != released:
                releases.append(ale.getEpisodeFrameNumber())
                released = unit
    finally:
        env.close()
    return score, releases


@pytest.mark.parametrize(("protocol", "seed", "noop_max"), [("paper", 102, 30),
                                                            ("paper", 107, 30),
                                                            ("machado", 100, 0)])
def test_balls_are_released_in_step_and_the_tenth_frame_is_open(protocol, seed, noop_max):
    score, releases = play(protocol, seed, noop_max)
    phases = [frame % 5 for frame in releases]
    # from the second ball on (after at most one slot's correction) every ball of frames 1-9
    # leaves the hand at the same frame mod 5; the tenth frame's first ball one slot (16
    # frames, +1 mod 5) later, for 9 pins; its second ball (a gutter ball) ends the game
    assert len(set(phases[1:-2])) == 1, phases
    assert phases[-2] == (phases[1] + 1) % 5, phases
    assert phases[0] in (phases[1], (phases[1] - 1) % 5), phases
    # strikes in frames 2-9 (and 1 when the first ball was in step), 9 and 0 in the tenth:
    # the ALE ends the game before bonus balls, so 267 is the most a game can score there
    first_in_step = phases[0] == phases[1]
    assert score == (267.0 if first_in_step else 257.0), (score, phases)
