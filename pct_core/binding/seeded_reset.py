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

The format is checked, not assumed: the first seeded reset of an environment reloads the ROM
as ale-py does, and only if the generator's text we compute for its seed is found, once, at the
end of the emulator's part of the saved state, do later seeded resets take the quick way.
Otherwise (another ALE, another C++ library's text) every seeded reset reloads, as before.
``tests/core/test_seeded_reset.py`` compares the two ways state for state on the emulator.
"""

from __future__ import annotations

import struct
from typing import Any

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


def _ale_seed(seeds: Any) -> int:
    return int(seeds[1]) & 0xFFFFFFFF


class QuickSeededReset(gym.Wrapper):
    """``reset(seed=s)`` as ale-py's, without reloading the ROM after the first seeded reset.

    Everything else (steps, unseeded resets, attributes) passes through unchanged.
    """

    def __init__(self, env: gym.Env) -> None:
        super().__init__(env)
        self._loaded: _LoadedState | None = None
        self._quick = True

    @staticmethod
    def applies_to(env: gym.Env) -> bool:
        """Whether ``env`` is an ale-py environment with the parts this wrapper uses."""
        ale_env = env.unwrapped
        return all(hasattr(ale_env, name) for name in ("ale", "seed_game", "load_game"))

    def reset(self, *, seed: int | None = None,
              options: dict[str, Any] | None = None) -> tuple[Any, dict[str, Any]]:
        if seed is None or not self._quick:
            return self.env.reset(seed=seed, options=options)
        ale_env = self.env.unwrapped
        gym.Env.reset(ale_env, seed=seed)  # what ale-py's reset does first: the env's own seed
        seeds = ale_env.seed_game(seed)
        ale_seed = _ale_seed(seeds)
        if ale_seed == 0xFFFFFFFF:  # the ALE reads it as -1: "seed from the clock"
            ale_env.load_game()
        elif self._loaded is None:
            ale_env.load_game()
            self._learn(ale_env, ale_seed)
        else:
            import ale_py

            ale_env.ale.restoreState(ale_py.ALEState(self._loaded.for_seed(ale_seed)))
        obs, info = self.env.reset(options=options)  # resets the game as ale-py's reset does
        info["seeds"] = seeds
        return obs, info

    def _learn(self, ale_env: Any, ale_seed: int) -> None:
        try:
            serialized = ale_env.ale.cloneState(include_rng=True).serialize()
            self._loaded = _LoadedState(bytes(serialized), ale_seed)
        except Exception:  # another ALE's layout: every seeded reset reloads the ROM
            self._quick = False
