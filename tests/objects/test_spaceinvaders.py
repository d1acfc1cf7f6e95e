"""The shipped Space Invaders hierarchy on the real emulator: it sees the cannon where the RAM
has it, presses FIRE so that the game (which reads the button on every other frame only) fires,
and shoots invaders down (a short game at frameskip 1, the RAM as the oracle)."""

from __future__ import annotations

from support import HIERARCHIES

import pct_core

SPEC = HIERARCHIES / "spaceinvaders.yaml"
# RAM (oracle only; OCAtari's space invaders annotations): 28 the cannon's x (its left column
# + 1), 18-23 one bit per living invader, a byte per row.
CANNON_X, INVADER_ROWS = 28, slice(18, 24)


def invaders(ram) -> int:
    return sum(bin(int(row)).count("1") for row in ram[INVADER_ROWS])


def test_the_cannon_fires_on_the_frames_the_game_reads_and_shoots_invaders():
    agent = pct_core.load(SPEC, protocol="paper")
    env = agent.make_env()
    try:
        ale = env.unwrapped.ale
        meanings = env.unwrapped.get_action_meanings()
        frame, _ = env.reset(seed=100)
        agent.reset(frame, seed=100)
        start = invaders(ale.getRAM())
        score, seen, near, fire, steps = 0.0, 0, 0, [], 600
        for _ in range(steps):
            action = agent.act(frame)
            fire.append("FIRE" in meanings[action])
            frame, reward, terminated, truncated, _ = env.step(action)
            score += reward
            ram = ale.getRAM().astype(int)
            if agent.signals["cannon_present"]:  # the cannon is drawn on some frames only
                seen += 1
                near += abs(agent.signals["cannon_x"] - (ram[CANNON_X] - 1 + 3)) <= 1
            assert not (terminated or truncated)
        killed = start - invaders(ale.getRAM())
    finally:
        env.close()
    assert seen > 0.3 * steps and near >= 0.95 * seen, (seen, near)
    # two presses in three: every press meets a frame the game reads
    assert all(fire[i] + fire[i + 1] + fire[i + 2] == 2 for i in range(0, steps - 3, 3)), fire[:12]
    assert killed >= 5 and score >= 5 * 5, (killed, score)  # 5-30 points an invader
