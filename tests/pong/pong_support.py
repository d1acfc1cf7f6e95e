"""Recorded Pong runs on the real emulator, with the RAM as an independent oracle.

One session-scoped run per protocol feeds the perception tests. The policy
cheats: it reads the RAM (allowed in tests only) to return the ball, and it
changes the contact offset at every hit, so the ball leaves our paddle at
every vertical speed the game has (0, +-1, +-2 px/frame) and bounces off both
walls.

Oracle (RAM addresses annotated by OCAtari and AtariARI, checked against pixels): ball left x = RAM[49] - 49; ball
top y = RAM[54] - 14 (+-1); our paddle top = RAM[51] - 13 (the frame shows it
one row higher half of the time); opponent top = RAM[50] - 15; our score RAM[14], the
opponent's RAM[13] (the game's counters; the screen shows a point a frame or two later).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import gymnasium as gym
import numpy as np
from pct_pong.perception import PongParams, PongPerceiver

from pct_core.api import EnvInfo

OFFSETS = (6, 0, 12, 2, 10, 4, 8, 1)  # contact offsets (ball top - paddle top) cycled per hit
@dataclass
class Record:
    """Per step: the oracle and each perceiver's signals (RGB and grayscale of the same frame)."""

    env_id: str
    frameskip: int
    ball_x: list[int] = field(default_factory=list)  # oracle ball left column
    ball_top: list[int] = field(default_factory=list)  # oracle ball top row
    paddle_top: list[int] = field(default_factory=list)
    opponent_top: list[int] = field(default_factory=list)
    rewards: list[float] = field(default_factory=list)
    our_score: list[int] = field(default_factory=list)  # oracle scores (RAM[14], RAM[13])
    opponent_score: list[int] = field(default_factory=list)
    signals: dict[str, list[dict[str, float]]] = field(default_factory=dict)

    def in_play(self, i: int) -> bool:
        """The oracle's ball is on the field (RAM[54] is 0 between points)."""
        return self.ball_top[i] > -14 and 0 <= self.ball_x[i] < 160


def oracle(ram: np.ndarray) -> tuple[int, int, int, int]:
    """(ball left x, ball top y, our paddle top, opponent top) from the RAM."""
    return int(ram[49]) - 49, int(ram[54]) - 14, int(ram[51]) - 13, int(ram[50]) - 15


class CheatPolicy:
    """Moves our paddle so the ball meets it at a contact offset that changes at every hit."""

    def __init__(self, frameskip: int) -> None:
        self.fs = frameskip
        self.prev: tuple[int, int] | None = None
        self.paddle: int | None = None
        self.hits = 0
        self.deadband = 3 if frameskip == 1 else 10

    def __call__(self, ram: np.ndarray) -> str:
        bx, by, pt, _ = oracle(ram)
        pv = pt - self.paddle if self.paddle is not None else 0
        self.paddle = pt
        target = 97.0
        if by > -14 and self.prev is not None:
            vx, vy = bx - self.prev[0], by - self.prev[1]
            if vx > 0:
                x, y, n = float(bx), float(by), 0
                while x < 139 and n < 400:  # step the ball to our paddle's column
                    x, y, n = x + vx, y + vy, n + 1
                    if y < 31:
                        y, vy = 62 - y, -vy
                    if y > 191.5:
                        y, vy = 383 - y, -vy
                target = y - OFFSETS[self.hits % len(OFFSETS)]
            elif self.prev[0] > bx and self.prev[0] >= 130:
                self.hits += 1  # the ball has just left our paddle
        self.prev = (bx, by) if by > -14 else None
        err = target - (pt + pv)
        return "LEFT" if err > self.deadband else "RIGHT" if err < -self.deadband else "NOOP"


def record_run(env_id: str, steps: int, seed: int = 0, random_play: bool = False) -> Record:
    """Play ``steps`` steps with the cheat policy; perceive every frame as RGB and as grayscale.

    ``random_play``: press uniformly random actions instead (the opponent then wins 21-0 or
    so, its score passing through every digit and two-digit number on the screen).
    """
    import ale_py

    gym.register_envs(ale_py)
    env = gym.make(env_id)  # RGB observations; grayscale read from the same emulator state
    ale = env.unwrapped.ale
    meanings = env.unwrapped.get_action_meanings()
    fs = int(env.unwrapped._frameskip)
    obs, _ = env.reset(seed=seed)
    info = {k: EnvInfo(env_id, shape, k, fs, tuple(meanings))
            for k, shape in (("rgb", (210, 160, 3)), ("grayscale", (210, 160)))}
    perceivers = {k: PongPerceiver(PongParams(), v) for k, v in info.items()}
    perceivers["rgb"].reset(obs)
    perceivers["grayscale"].reset(ale.getScreenGrayscale())
    rec = Record(env_id, fs, signals={k: [] for k in perceivers})
    policy = CheatPolicy(fs)
    rng = np.random.default_rng(seed)
    for _ in range(steps):
        action = (int(rng.integers(len(meanings))) if random_play
                  else meanings.index(policy(ale.getRAM())))
        obs, reward, term, trunc, _ = env.step(action)
        rec.signals["rgb"].append(perceivers["rgb"].perceive(obs))
        rec.signals["grayscale"].append(perceivers["grayscale"].perceive(ale.getScreenGrayscale()))
        bx, by, pt, ot = oracle(ale.getRAM())
        rec.ball_x.append(bx)
        rec.ball_top.append(by)
        rec.paddle_top.append(pt)
        rec.opponent_top.append(ot)
        rec.rewards.append(float(reward))
        ram = ale.getRAM()
        rec.our_score.append(int(ram[14]))
        rec.opponent_score.append(int(ram[13]))
        if term or trunc:
            break
    env.close()
    return rec
