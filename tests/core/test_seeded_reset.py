"""A seeded reset without the ROM reload leaves the emulator exactly where ale-py's reset does.

Each case plays the same seeds and the same random presses in an environment made by
`make_env` (the quick reset) and in a plain `gym.make` one (ale-py's reset, a ROM load each
time), and compares the whole saved state (console, the game's settings and the sticky-action
generator), the frames, rewards, flags and infos, step for step.
"""

from __future__ import annotations

import contextvars
import functools

import gymnasium as gym
import numpy as np
import pytest

from pct_core.binding import seeded_reset
from pct_core.binding.env_pool import EnvPool, pooled_envs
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
    assert quick.quick, "the layout was not recognised: every seeded reset reloaded the ROM"


def outside_any_pool(test):
    """Run ``test`` where no pool is open (the suite has one: tests/conftest.py)."""
    @functools.wraps(test)
    def run(*args, **kwargs):
        return contextvars.Context().run(test, *args, **kwargs)
    return run


@outside_any_pool
def test_an_unrecognised_layout_falls_back_to_reloading(monkeypatch):
    monkeypatch.setattr(seeded_reset, "mt19937_text", lambda seed: b"not the generator")
    quick = make_env(EnvSpec(id="ALE/Breakout-v5"))
    register_ale()
    plain = gym.make("ALE/Breakout-v5", disable_env_checker=True)
    play_both(quick, plain, steps=20, seeds=(3, 4))
    assert not quick.quick


def test_the_generator_text_is_the_one_the_emulator_saves():
    env = make_env(EnvSpec(id="ALE/Breakout-v5"))
    _, info = env.reset(seed=11)
    ale_seed = int(info["seeds"][1])
    assert mt19937_text(ale_seed) in saved(env)
    assert mt19937_text(ale_seed + 1) not in saved(env)


def test_a_changed_setting_reloads_the_rom_as_ale_py_would():
    quick = make_env(EnvSpec(id="ALE/Breakout-v5"))
    register_ale()
    plain = gym.make("ALE/Breakout-v5", disable_env_checker=True)
    for env in (quick, plain):
        env.unwrapped.ale.setFloat("repeat_action_probability", 0.0)
    play_both(quick, plain, steps=40, seeds=(3,))
    assert quick.quick  # learnt again from that load


@outside_any_pool
def test_a_pooled_environment_plays_as_a_new_one_and_is_not_shared():
    spec = EnvSpec(id="ALE/Pong-v5")
    register_ale()
    with pooled_envs() as pool:
        first = make_env(spec)
        inner = first.unwrapped
        first.reset(seed=1)
        for _ in range(50):
            first.step(2)  # left mid-game
        first.close()
        first.close()  # twice: still one idle environment, not two
        assert len(pool) == 1
        with pytest.raises(RuntimeError, match="this environment was closed"):
            first.step(0)
        again = make_env(spec)
        assert again.unwrapped is inner and len(pool) == 0
        other = make_env(spec)  # none idle: a new one
        assert other.unwrapped is not inner
        assert make_env(EnvSpec(id="ALE/Pong-v5", kwargs={"frameskip": 2})).unwrapped \
            is not inner
        play_both(again, gym.make("ALE/Pong-v5", disable_env_checker=True), steps=40,
                  seeds=(3,))
        again.close()
    assert len(pool) == 0  # leaving the pool closes what it kept
    with pooled_envs() as outer, pooled_envs() as inner_pool:
        assert inner_pool is outer  # an open pool is used as it is


def test_the_pool_keeps_at_most_its_capacity_and_nothing_across_a_fork():
    pool = EnvPool(capacity=2)
    closed = []

    class Idle:
        def close(self):
            closed.append(self)

    items = [Idle() for _ in range(3)]
    for item in items:
        assert pool.give("key", item)
    assert len(pool) == 2 and closed == [items[0]]  # the oldest is closed
    assert pool.take("key") is items[2] and pool.take("other") is None
    pool._pid = -1  # as a forked child sees its parent's pool
    assert pool.take("key") is None and not pool.give("key", Idle())
    with pytest.raises(ValueError, match="capacity must be >= 1, got 0"):
        EnvPool(capacity=0)
