"""A seeded reset of an ALE environment without reloading its ROM, to the same state.

Why: ale-py's ``reset(seed=s)`` reloads the ROM so that the emulator's random number generator
(the one that makes sticky actions) starts from ``s``. Loading a ROM costs about 0.2 s, mostly a
colour table the ALE rebuilds each time, and every episode of ``pct eval``, ``pct bench``,
``pct tune`` and the test suite starts with one.

What the reload leaves behind is known exactly: the console just after a load does not depend
on the seed (its own generator starts from the fixed ``system_random_seed``), and the
environment's generator is a ``std::mt19937`` seeded with the ALE seed and not yet drawn from.
So the state just after the first load (``cloneState(include_rng=True)``) is kept, and a later
seed's state is that one with the generator's text replaced by the seed's. Restoring it and
then resetting the game runs the same emulation as the reload would.

The format is checked, not assumed: the state is learnt from the load that created the
environment, and only if the generator's text we compute for that load's seed is found, once,
at the end of the emulator's part of the saved state, do seeded resets take the quick way.
Otherwise (another ALE, another C++ library's text) every seeded reset reloads, as before; so
does one after an ALE setting a load reads has changed.
``tests/core/test_seeded_reset.py`` compares the two ways state for state on the emulator.
"""

from __future__ import annotations

import struct
from typing import Any, NamedTuple

import gymnasium as gym

_INT = struct.Struct("<i")
# ALEState.serialize(): six ints (paddles, frame numbers, mode, difficulty), the emulator's
# state as a length-prefixed string (the console, the game's settings, a flag, the generator),
# then two ints (the paddle limits).
_HEAD = 6 * _INT.size
_TAIL = 2 * _INT.size
_MT_WORDS = 624


def mt19937_text(seed: int) -> bytes:
    """The text ``std::mt19937(seed)`` writes with ``operator<<`` in libstdc++, before any draw:
    its 624 state words, then its position (624)."""
    words = [seed & 0xFFFFFFFF]
    for index in range(1, _MT_WORDS):
        previous = words[-1]
        words.append((1812433253 * (previous ^ (previous >> 30)) + index) & 0xFFFFFFFF)
    return (" ".join(map(str, words)) + f" {_MT_WORDS}").encode("ascii")


class _LoadedState:
    """The saved state just after a ROM load, split around its generator's text."""

    def __init__(self, serialized: bytes, ale_seed: int) -> None:
        if len(serialized) < _HEAD + _INT.size + _TAIL:
            raise ValueError("saved state too short")
        (inner,) = _INT.unpack_from(serialized, _HEAD)
        inner_end = _HEAD + _INT.size + inner
        if inner_end + _TAIL != len(serialized):
            raise ValueError("saved state is not laid out as expected")
        text = mt19937_text(ale_seed)
        field = _INT.pack(len(text)) + text
        start = inner_end - len(field)
        if serialized[start:inner_end] != field or serialized.count(field) != 1:
            raise ValueError("the generator's text is not where it was expected")
        self._head = serialized[:_HEAD]
        self._console = serialized[_HEAD + _INT.size:start]
        self._tail = serialized[inner_end:]

    def for_seed(self, ale_seed: int) -> bytes:
        text = mt19937_text(ale_seed)
        inner = self._console + _INT.pack(len(text)) + text
        return self._head + _INT.pack(len(inner)) + inner + self._tail


def _uint32(value: Any) -> int:
    """The ALE seed as the emulator seeds its generator with it (an int32 setting, cast)."""
    return int(value) & 0xFFFFFFFF


_SETTINGS = ("repeat_action_probability", "frame_skip", "max_num_frames_per_episode",
             "system_random_seed", "color_averaging", "truncate_on_loss_of_life")
"""The ALE settings a ROM load reads: if one changes, the next seeded reset reloads."""


def _settings(ale: Any) -> tuple[Any, ...]:
    values = []
    for name in _SETTINGS:
        try:
            values.append(ale.getString(name))
        except Exception:  # an ALE without the setting
            values.append(None)
    return tuple(values)


class IdleEnv(NamedTuple):
    """A closed environment kept by a pool, with what its quick resets learnt."""

    env: gym.Env
    loaded: _LoadedState | None
    settings: tuple[Any, ...]

    def close(self) -> None:
        self.env.close()


class _Released:
    """What a :class:`QuickSeededReset` wraps once it has returned its environment to a pool."""

    def __getattr__(self, name: str) -> Any:
        raise RuntimeError("this environment was closed (its emulator now plays elsewhere)")


class QuickSeededReset(gym.Wrapper):
    """``reset(seed=s)`` as ale-py's, without reloading the ROM.

    The state a ROM load leaves is learnt from the load that created the environment (or
    handed over with it from a pool). Everything else (steps, unseeded resets, attributes)
    passes through unchanged. With a ``pool``, ``close()`` returns the environment to it.
    """

    def __init__(self, env: gym.Env, *, pool: Any = None, key: Any = None,
                 idle: IdleEnv | None = None) -> None:
        super().__init__(env)
        self._pool, self._key = pool, key
        self._closed = False
        if idle is not None:
            self._loaded, self._settings = idle.loaded, idle.settings
        else:  # just made: the emulator is as the ROM load left it
            self._loaded, self._settings = None, ()
            ale = env.unwrapped.ale
            self._learn(_uint32(ale.getInt("random_seed")))

    @staticmethod
    def applies_to(env: gym.Env) -> bool:
        """Whether ``env`` is an ale-py environment with the parts this wrapper uses."""
        ale_env = env.unwrapped
        return all(hasattr(ale_env, name) for name in ("ale", "seed_game", "load_game"))

    def reset(self, *, seed: int | None = None,
              options: dict[str, Any] | None = None) -> tuple[Any, dict[str, Any]]:
        if seed is None:
            return self.env.reset(options=options)
        ale_env = self.env.unwrapped
        gym.Env.reset(ale_env, seed=seed)  # what ale-py's reset does first: the env's own seed
        seeds = ale_env.seed_game(seed)
        ale_seed = _uint32(seeds[1])
        if (self._loaded is None or ale_seed == 0xFFFFFFFF  # the ALE reads it as -1: the clock
                or _settings(ale_env.ale) != self._settings):
            ale_env.load_game()
            self._learn(ale_seed)
        else:
            import ale_py

            ale_env.ale.restoreState(ale_py.ALEState(self._loaded.for_seed(ale_seed)))
        obs, info = self.env.reset(options=options)  # resets the game as ale-py's reset does
        info["seeds"] = seeds
        return obs, info

    def _learn(self, ale_seed: int) -> None:
        """Keep the state the ROM load just left (None if its layout is not the expected one:
        then every seeded reset reloads the ROM)."""
        ale = self.env.unwrapped.ale
        self._settings = _settings(ale)
        try:
            serialized = ale.cloneState(include_rng=True).serialize()
            self._loaded = _LoadedState(bytes(serialized), ale_seed)
        except Exception:  # another ALE's layout
            self._loaded = None

    @property
    def quick(self) -> bool:
        """Whether the next seeded reset restores a state instead of reloading the ROM."""
        return self._loaded is not None

    def close(self) -> None:
        if self._closed:
            return
        self._closed = True
        idle = IdleEnv(self.env, self._loaded, self._settings)
        if self._pool is not None and self._pool.give(self._key, idle):
            self.env = _Released()  # type: ignore[assignment]
            return
        self.env.close()
