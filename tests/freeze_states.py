"""Saved emulator states shortly before the freezes, so that the freeze tests need not emulate
the 65,000 frames before them every time.

A freeze test needs a game still under way near episode frame 65,000. A scripted player gets
there from ``reset(seed=0)`` in about 7 s of emulation alone (the emulator's own cost, about
110 us a frame here). The state it reaches is saved once, with what the episode loop had
counted by then, as ``tests/data/freeze/NAME.state`` (the ALE's own serialised state) and
``NAME.json``. A test restores the state and plays the rest through the real episode loop
(:func:`pct_core.play.runner.play`, the loop ``run_episode`` runs after the reset).

The files are only used when they match: the same ale-py version (the state's format is the
ALE's), the same environment and the same stop frame. Otherwise the test plays from the reset
as before, so that nothing is skipped. ``python tests/freeze_states.py`` writes them again
(after an ale-py upgrade, say).
"""

from __future__ import annotations

import json
import sys
from dataclasses import asdict, dataclass
from pathlib import Path

import ale_py
import gymnasium as gym

from pct_core.play.runner import PlayState, play

DATA = Path(__file__).resolve().parent / "data" / "freeze"
SEED = 0


@dataclass(frozen=True)
class Saved:
    """A saved state: its file name, the environment id and the frame it was saved at."""

    name: str
    env_id: str
    stop_frame: int


@dataclass
class Counted:
    """What the episode loop had counted at the stop frame, and the player's step count."""

    ale_py: str
    env_id: str
    stop_frame: int
    frame_number: int
    lives: int
    score: float
    lives_lost: int
    steps: int
    player_step: int


def reach(env: gym.Env, player, saved: Saved) -> PlayState:
    """Bring ``env`` and ``player`` to ``saved.stop_frame`` of the seed-0 game and return the
    episode loop's state there: restored from the saved files when they match, else played
    from the reset (what the files were made by)."""
    counted = _matching(saved, env)
    if counted is None:
        return _play_to(env, player, saved)
    env.reset(seed=SEED)  # as the saved game began (and gymnasium wants a reset before a step)
    ale = env.unwrapped.ale
    ale.restoreState(ale_py.ALEState((DATA / f"{saved.name}.state").read_bytes()))
    assert ale.getEpisodeFrameNumber() == counted.frame_number, "the state is not the one saved"
    player.step = counted.player_step
    return PlayState(env.unwrapped._get_obs(), counted.lives, counted.frame_number,
                     counted.score, counted.lives_lost, counted.steps)


def _matching(saved: Saved, env: gym.Env) -> Counted | None:
    meta = DATA / f"{saved.name}.json"
    if not meta.exists() or not (DATA / f"{saved.name}.state").exists():
        return None
    counted = Counted(**json.loads(meta.read_text(encoding="utf-8")))
    same = (counted.ale_py == ale_py.__version__ and counted.env_id == saved.env_id
            == env.spec.id and counted.stop_frame == saved.stop_frame)
    return counted if same else None


def _play_to(env: gym.Env, player, saved: Saved) -> PlayState:
    """``run_episode``'s start (reset with the seed, no no-ops, the player's reset), then the
    episode loop up to the stop frame."""
    frame, info = env.reset(seed=SEED)
    player.reset(frame, SEED)
    state = PlayState(frame, info["lives"])
    play(env, player, state, frame_cap=saved.stop_frame)
    assert not (state.terminated or state.truncated or state.frozen), "the game ended early"
    return state


def save(env: gym.Env, player, saved: Saved) -> Path:
    """Play ``saved``'s game from the reset to its stop frame and write its two files."""
    state = _play_to(env, player, saved)
    DATA.mkdir(parents=True, exist_ok=True)
    ale = env.unwrapped.ale
    (DATA / f"{saved.name}.state").write_bytes(ale.cloneState(include_rng=True).serialize())
    counted = Counted(ale_py.__version__, saved.env_id, saved.stop_frame, state.frame_number,
                      state.lives, state.score, state.lives_lost, state.steps, player.step)
    path = DATA / f"{saved.name}.json"
    path.write_text(json.dumps(asdict(counted), indent=1) + "\n", encoding="utf-8")
    return path


def main() -> int:
    """Write every freeze test's saved state again."""
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    sys.path[1:1] = [str(Path(__file__).resolve().parent / d) for d in ("breakout", "pong")]
    import test_breakout_freeze
    import test_pong_freeze

    from pct_core.binding.envs import make_env

    for module in (test_breakout_freeze, test_pong_freeze):
        env = make_env(module.ENV)
        try:
            print(save(env, module.PLAYER(env), module.SAVED))
        finally:
            env.close()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
