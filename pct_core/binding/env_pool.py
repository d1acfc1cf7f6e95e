"""Closed ALE environments kept for the next one of the same id, kwargs and render mode.

Why: creating an ALE environment loads its ROM, about 0.2 s (mostly a colour table the ALE
rebuilds for every load), and one command often makes many environments of one game: `pct
bench` the hierarchy's and the random agent's, `pct tune` one per trial, `pct explore` one
per candidate hierarchy, the spec check one before the command's own. A pool, opened for the
length of a command (:func:`pooled_envs`, around every ``pct`` command), takes an environment
back on ``close()`` and hands it to the next :func:`~pct_core.binding.envs.make_env` of the same
key instead of loading the ROM again.

A reused environment is as good as a new one: every episode starts with a seeded reset, and a
seeded reset restores the whole emulator state a ROM load leaves
(:mod:`pct_core.binding.seeded_reset`), whatever the environment played before. An unseeded
reset of a new environment starts from a seed drawn from the operating system's entropy, of
a reused one from where its generator was: neither can be repeated.

The pool is scoped, not global: it lives in a context variable set by :func:`pooled_envs`, and
outside one ``make_env`` and ``close()`` behave exactly as gymnasium's. It only hands out
environments created in the same process (a forked worker never shares its parent's), at most
``capacity`` of them are kept (the oldest beyond it is closed), and leaving the outermost
:func:`pooled_envs` closes them all.
"""

from __future__ import annotations

import contextlib
import os
from collections import OrderedDict
from collections.abc import Hashable, Iterator
from contextvars import ContextVar
from typing import Any

DEFAULT_CAPACITY = 32
"""Idle environments a command keeps (about 1 MB each): one per game of a `pct bench` table,
whose spec check makes every game's environment before the first is played."""


class EnvPool:
    """Idle environments by key, oldest first; only this process's."""

    def __init__(self, capacity: int = DEFAULT_CAPACITY) -> None:
        if capacity < 1:
            raise ValueError(f"capacity must be >= 1, got {capacity}")
        self.capacity = capacity
        self._pid = os.getpid()
        self._idle: OrderedDict[int, tuple[Hashable, Any]] = OrderedDict()

    def take(self, key: Hashable) -> Any | None:
        """An idle environment of ``key`` (the most recently returned), or None."""
        if os.getpid() != self._pid:
            return None
        for ident in reversed(self._idle):
            if self._idle[ident][0] == key:
                return self._idle.pop(ident)[1]
        return None

    def give(self, key: Hashable, env: Any) -> bool:
        """Keep ``env`` for a later :meth:`take`; False (the caller closes it) in another
        process."""
        if os.getpid() != self._pid:
            return False
        self._idle[id(env)] = (key, env)
        while len(self._idle) > self.capacity:
            _, (_, oldest) = self._idle.popitem(last=False)
            _close(oldest)
        return True

    def __len__(self) -> int:
        return len(self._idle)

    def close(self) -> None:
        """Close every idle environment (in this process)."""
        idle, self._idle = self._idle, OrderedDict()
        if os.getpid() == self._pid:
            for _, env in idle.values():
                _close(env)


def _close(env: Any) -> None:
    try:
        env.close()
    except Exception:  # an environment that fails to close is dropped all the same
        pass


_CURRENT: ContextVar[EnvPool | None] = ContextVar("pct_env_pool", default=None)


def current_pool() -> EnvPool | None:
    """The pool of the innermost :func:`pooled_envs`, if any."""
    return _CURRENT.get()


@contextlib.contextmanager
def pooled_envs(capacity: int = DEFAULT_CAPACITY) -> Iterator[EnvPool]:
    """Pool the environments made and closed inside; a pool already open is used as it is."""
    pool = _CURRENT.get()
    if pool is not None:
        yield pool
        return
    pool = EnvPool(capacity)
    token = _CURRENT.set(pool)
    try:
        yield pool
    finally:
        _CURRENT.reset(token)
        pool.close()
