"""Recorded Breakout runs on the real emulator, with the RAM as an independent oracle.

Helpers and fixtures for ``test_breakout_emulator.py`` (a plain module, not a
``conftest.py``, so that it does not shadow the top-level ``conftest``). One
run per protocol feeds every test (the emulator is the slow part). The policy cheats: it reads the RAM (allowed in
tests only) to keep the ball in play and aims off-centre so that the ball
digs through the wall and reaches the space above it, the hardest place for
the perceiver, within a few thousand frames.

Oracle (RAM addresses annotated by OCAtari and AtariARI, checked against pixels): paddle left edge x =
RAM[72] - 47; ball left x = RAM[99] - 49; ball top y = RAM[101] + 9 (drawn
one row higher above the bottom of the bricks); no ball when RAM[101] == 0 or
y > 196.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import gymnasium as gym
import numpy as np
import pytest
from pct_breakout.perception import BreakoutParams, BreakoutPerceiver

from pct_core.api import EnvInfo
from pct_perception.grid import filled_cells
from pct_perception.trajectory import crossing_horizontal

BALL_TOL = 2.0  # px, ball centre vs oracle
BRICKS_TOP, BRICKS_BOTTOM = 57, 93


@dataclass
class Record:
    """Per step: the oracle, the pixel-visibility of the ball, and each perceiver's signals."""

    env_id: str
    frameskip: int
    ball_x: list[float] = field(default_factory=list)  # oracle ball centre
    ball_y: list[float] = field(default_factory=list)
    in_play: list[bool] = field(default_factory=list)  # the RAM says a ball is on the field
    visible: list[bool] = field(default_factory=list)  # some ball pixel outside intact bricks
    paddle_left: list[int] = field(default_factory=list)
    reward: list[float] = field(default_factory=list)
    signals: dict[str, list[dict[str, float]]] = field(default_factory=dict)
    state: object = None  # an ale_py.ALEState saved during the run

    def region(self, i: int) -> str:
        y = self.ball_y[i] - 1.5
        return "above" if y < BRICKS_TOP else "among" if y < BRICKS_BOTTOM else "below"


def oracle(ram: np.ndarray) -> tuple[float, float, bool, int]:
    """(ball centre x, ball centre y, ball in play, paddle left) from the RAM."""
    bx, by, px = int(ram[99]) - 49, int(ram[101]) + 9, int(ram[72]) - 47
    return bx + 0.5, by + 1.5, bool(ram[101] != 0 and by <= 196), px


def ball_visible(frame_rgb: np.ndarray, bx: float, by: float) -> bool:
    """Whether any pixel of the ball (oracle box, +-1 row) is lit outside the intact bricks."""
    x0, y0 = int(bx - 0.5), int(by - 1.5)
    lit = frame_rgb[:, :, 0] > 0
    bricks = np.zeros_like(lit)
    cells = filled_cells(lit[BRICKS_TOP:BRICKS_BOTTOM, 8:152], 6, 8)
    bricks[BRICKS_TOP:BRICKS_BOTTOM, 8:152] = np.kron(cells, np.ones((6, 8), dtype=bool))
    rows = slice(max(32, y0 - 1), min(189, y0 + 4))
    cols = slice(max(8, x0), min(152, x0 + 2))
    return bool((lit[rows, cols] & ~bricks[rows, cols]).any())


class CheatPolicy:
    """Moves the paddle under the ball's landing point (from the RAM), ``offset`` px off-centre.

    An off-centre hit sends the ball on steep paths that dig a tunnel through
    the wall; ``brake`` anticipates the paddle's own motion to avoid overshoot.
    """

    def __init__(self, offset: float = 6.0, deadband: float = 2.0, brake: float = 1.0) -> None:
        self.offset, self.deadband, self.brake = offset, deadband, brake
        self.track: list[tuple[float, float]] = []
        self.paddle: int | None = None

    def __call__(self, ram: np.ndarray) -> str:
        bx, by, in_play, px = oracle(ram)
        pv = px - self.paddle if self.paddle is not None else 0
        self.paddle = px
        if not in_play:
            self.track = []
            return "FIRE"
        track = self.track
        track.append((bx, by))
        del track[:-6]
        target = bx
        if len(track) >= 2:
            # Mean velocity over the recent frames without a change of direction.
            dx, dy = track[-1][0] - track[-2][0], track[-1][1] - track[-2][1]
            j = len(track) - 1
            while j > 0 and (track[j][1] - track[j - 1][1]) * dy > 0 \
                    and (track[j][0] - track[j - 1][0]) * dx >= 0:
                j -= 1
            n = max(1, len(track) - 1 - j)
            vx, vy = (track[-1][0] - track[j][0]) / n, (track[-1][1] - track[j][1]) / n
            if vy > 0:
                c = crossing_horizontal(bx, by, vx, vy, 187.5, 8.5, 150.5)
                target = c.position if c else bx
        err = target - 7.5 + self.offset - (px + self.brake * pv)
        return "RIGHT" if err > self.deadband else "LEFT" if err < -self.deadband else "NOOP"


def record_run(env_id: str, steps: int, seed: int = 0, start_state=None, save_state_at: int | None = None,
               policy: CheatPolicy | None = None, params: BreakoutParams | None = None) -> Record:
    """Play ``steps`` steps with the cheat policy; perceive every frame as RGB and as grayscale.

    ``start_state`` (an ``ALEState``) starts mid-game, e.g. from a frameskip-1
    run; ``save_state_at`` stores the emulator state after that many steps in
    ``Record.state``; ``params`` are the perceivers' (the defaults if not given).
    """
    import ale_py

    gym.register_envs(ale_py)
    env = gym.make(env_id)  # RGB observations; grayscale from the same emulator state
    ale = env.unwrapped.ale
    meanings = env.unwrapped.get_action_meanings()
    fs = int(env.unwrapped._frameskip)
    obs, _ = env.reset(seed=seed)
    if start_state is not None:
        ale.restoreState(start_state)
        obs, *_ = env.step(meanings.index("NOOP"))
    info = {k: EnvInfo(env_id, shape, k, fs, tuple(meanings))
            for k, shape in (("rgb", (210, 160, 3)), ("grayscale", (210, 160)))}
    perceivers = {k: BreakoutPerceiver(params or BreakoutParams(), v) for k, v in info.items()}
    perceivers["rgb"].reset(obs)
    perceivers["grayscale"].reset(ale.getScreenGrayscale())
    rec = Record(env_id, fs, signals={k: [] for k in perceivers})
    policy = policy or CheatPolicy()
    for i in range(steps):
        if i == save_state_at:
            rec.state = ale.cloneState()
        action = meanings.index(policy(ale.getRAM()))
        obs, reward, term, trunc, _ = env.step(action)
        rec.reward.append(float(reward))
        gray = ale.getScreenGrayscale()
        rec.signals["rgb"].append(perceivers["rgb"].perceive(obs))
        rec.signals["grayscale"].append(perceivers["grayscale"].perceive(gray))
        bx, by, in_play, px = oracle(ale.getRAM())
        rec.ball_x.append(bx)
        rec.ball_y.append(by)
        rec.in_play.append(in_play)
        rec.visible.append(in_play and ball_visible(obs, bx, by))
        rec.paddle_left.append(px)
        if term or trunc:
            break
    env.close()
    return rec


@pytest.fixture(scope="module")
def fs1_run() -> Record:
    """3600 frames of BreakoutNoFrameskip-v4: the ball is above the bricks from frame ~2800."""
    return record_run("BreakoutNoFrameskip-v4", 3600, save_state_at=3000)


@pytest.fixture(scope="module")
def fs4_run(fs1_run: Record) -> Record:
    """ALE/Breakout-v5 (frameskip 4, sticky actions) from a late state of the frameskip-1 run."""
    return record_run("ALE/Breakout-v5", 600, start_state=fs1_run.state,
                      policy=CheatPolicy(offset=0.0, deadband=6.0))


@pytest.fixture(scope="module")
def fs4_keep_run(fs1_run: Record) -> Record:
    """The same game as :func:`fs4_run`, perceived with ``bounces_keep_speed`` (breakout-v5.yaml)."""
    return record_run("ALE/Breakout-v5", 600, start_state=fs1_run.state,
                      policy=CheatPolicy(offset=0.0, deadband=6.0),
                      params=BreakoutParams(bounces_keep_speed=True))


@pytest.fixture(scope="module")
def fs4_vx_step_run(fs1_run: Record) -> Record:
    """The same game as :func:`fs4_keep_run`, with ``ball_vx_step`` 0.5 too (breakout-v5.yaml)."""
    return record_run("ALE/Breakout-v5", 600, start_state=fs1_run.state,
                      policy=CheatPolicy(offset=0.0, deadband=6.0),
                      params=BreakoutParams(bounces_keep_speed=True, ball_vx_step=0.5))
