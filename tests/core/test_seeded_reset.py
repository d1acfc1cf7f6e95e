"""A seeded reset without the ROM reload leaves the emulator exactly where ale-py's reset does.

Each case plays the same seeds and the same random presses in an environment made by
`make_env` (the quick reset) and in a plain `gym.make` one (ale-py's reset, a ROM load each
time), and compares the whole saved state (console, the game's settings and the sticky-action
generator), the frames, rewards, flags and infos, step for step.
"""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest

from pct_core.binding import seeded_reset
from pct_core.binding.envs import make_env, register_ale
from pct_core.binding.seeded_reset import QuickSeededReset, mt19937_text
from pct_core.spec.model import EnvSpec

SEEDS = (3, 2**31 + 5, 3)  # a seed again after another, and one far from the first


def saved(env: gym.Env) -> bytes:
    return bytes(env.unwrapped.ale.cloneState(include_rng=True).serialize())


def play_both(quick: gym.Env, plain: gym.Env, steps: int, seeds=SEEDS) -> None:
    presses = np.random.default_rng(0)
    for seed in seeds:
        frame_q, info_q = quick.reset(seed=seed)
        frame_p, info_p = plain.reset(seed=seed)
        assert np.array_equal(frame_q, frame_p) and repr(info_q) == repr(info_p), seed
        assert saved(quick) == saved(plain), seed
        assert (quick.unwrapped.np_random.bit_generator.state
                == plain.unwrapped.np_random.bit_generator.state)
        for step in range(steps):
            action = int(presses.integers(quick.action_space.n))
            got, want = quick.step(action), plain.step(action)
            assert np.array_equal(got[0], want[0]), (seed, step)
            assert got[1:4] == want[1:4] and repr(got[4]) == repr(want[4]), (seed, step)
        assert saved(quick) == saved(plain), seed


@pytest.mark.parametrize("env_id, kwargs", [
    ("ALE/Breakout-v5", {}),                              # joystick, sticky actions 0.25
    ("ALE/Pong-v5", {"full_action_space": True}),         # paddles, sticky actions
    ("TennisNoFrameskip-v4", {"mode": 2, "difficulty": 1}),  # no sticky actions, a mode
])
def test_the_quick_reset_gives_ale_pys_state_step_for_step(env_id, kwargs):
    quick = make_env(EnvSpec(id=env_id, kwargs=kwargs))
    register_ale()
    plain = gym.make(env_id, disable_env_checker=True, **kwargs)
    assert isinstance(quick, QuickSeededReset)
    play_both(quick, plain, steps=150)
    assert quick._quick, "the layout was not recognised: every seeded reset reloaded the ROM"


def test_an_unrecognised_layout_falls_back_to_reloading(monkeypatch):
    monkeypatch.setattr(seeded_reset, "mt19937_text", lambda seed: b"not the generator")
    quick = make_env(EnvSpec(id="ALE/Breakout-v5"))
    register_ale()
    plain = gym.make("ALE/Breakout-v5", disable_env_checker=True)
    play_both(quick, plain, steps=20, seeds=(3, 4))
    assert not quick._quick


def test_the_generator_text_is_the_one_the_emulator_saves():
    env = make_env(EnvSpec(id="ALE/Breakout-v5"))
    _, info = env.reset(seed=11)
    ale_seed = int(info["seeds"][1])
    assert mt19937_text(ale_seed) in saved(env)
    assert mt19937_text(ale_seed + 1) not in saved(env)
