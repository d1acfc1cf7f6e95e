"""Time limits of play: a step or an episode that takes too long ends as ``timeout``.

A perceiver that blocks (a lock never released, a network call, an endless
loop) would otherwise hang ``pct run`` and every worker of ``pct eval`` for
ever. :class:`Watchdog` enforces :class:`TimeLimits` inside the process that
plays, at no cost per step: a timer wakes it a few times per limit, it reads
the emulator's frame counter, and if the counter has not moved for the step
limit (or the episode has run past its limit) it raises
:class:`EpisodeTimeout` in the playing code.

That works wherever the playing code returns to the interpreter now and then
(Python code, ``time.sleep``, lock waits, most I/O). Native code that never
does cannot be interrupted from inside; the process backend of ``pct eval``
covers that case from outside: each worker publishes when it last saw
progress (``heartbeat``), and the parent kills a worker that stopped (see
:mod:`pct_core.evaluation.backends`).
"""

from __future__ import annotations

import math
import signal
import threading
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from types import TracebackType
from typing import Any, TypeVar

from pct_core.errors import EpisodeTimeoutError

DEFAULT_STEP_SECONDS = 300.0
"""A single agent step (perceive, control, act, emulate) this long is a hang, not a slow step:
the slowest shipped spec takes well under 0.1 s for its slowest step, but a first step that
compiles the numba detector took over 60 s on a machine running four evaluations at once."""
DEFAULT_EPISODE_SECONDS = 4 * 3600.0
"""An episode this long is a hang: the 108,000-frame cap of every protocol is reached in minutes."""

TIMEOUT = "timeout"
"""The end reason of an episode stopped by a time limit."""


@dataclass(frozen=True)
class TimeLimits:
    """Seconds a step and an episode may take (``None``: no limit)."""

    step_seconds: float | None = DEFAULT_STEP_SECONDS
    episode_seconds: float | None = DEFAULT_EPISODE_SECONDS

    def __post_init__(self) -> None:
        for name in ("step_seconds", "episode_seconds"):
            value = getattr(self, name)
            if value is not None and not (math.isfinite(value) and value > 0):
                raise ValueError(f"{name} must be a positive number of seconds or None, "
                                 f"not {value!r}")

    @property
    def any(self) -> bool:
        return self.step_seconds is not None or self.episode_seconds is not None

    @property
    def tick_seconds(self) -> float:
        """How often the watchdog looks: a quarter of the shorter limit, 0.05-5 s."""
        shortest = min(v for v in (self.step_seconds, self.episode_seconds, math.inf)
                       if v is not None)
        return min(5.0, max(0.05, shortest / 4))


NO_LIMITS = TimeLimits(None, None)
DEFAULT_LIMITS = TimeLimits()


class EpisodeTimeout(BaseException):
    """Raised in the playing code when a limit passes.

    A ``BaseException`` (like ``KeyboardInterrupt``), so a plugin's ``except
    Exception`` cannot swallow it and play on.
    """


def limit_message(which: str, seconds: float, option: str | None) -> str:
    """``WHICH took longer than its time limit of N s`` and, with ``option``, how to set it."""
    how = f" (set it with {option}; 0 means no limit)" if option else ""
    return f"{which} took longer than its time limit of {seconds:g} s{how}"


STEP_OPTION, EPISODE_OPTION = "--step-timeout", "--episode-timeout"


class Watchdog:
    """Enforce ``limits`` in this thread while the ``with`` block runs.

    ``progress`` returns a number that grows while play goes on (the emulator's
    frame counter; ``None``: not known, and only the episode limit holds);
    ``heartbeat`` is told the monotonic time whenever it was seen to grow. Only
    the main thread of a process can receive the timer's signal: elsewhere (or
    with no limits) the watchdog does nothing. A watchdog inside another one
    (a trial inside a command) puts the outer one's timer back when it ends.
    """

    def __init__(self, limits: TimeLimits, progress: Callable[[], int] | None,
                 heartbeat: Callable[[float], None] | None = None, *,
                 step_name: str = "a step", step_option: str | None = STEP_OPTION) -> None:
        self.limits = limits
        self.step_name, self.step_option = step_name, step_option
        self.progress = progress
        self.heartbeat = heartbeat
        self.active = limits.any and threading.current_thread() is threading.main_thread()
        self._previous: Any = None
        self._previous_timer = (0.0, 0.0)
        self._fired = False

    def __enter__(self) -> Watchdog:
        now = time.monotonic()
        self.started = self.last_moved = now
        self.last_seen = self._read()
        if self.heartbeat is not None:
            self.heartbeat(now)
        if self.active:
            self._previous = signal.signal(signal.SIGALRM, self._tick)
            tick = self.limits.tick_seconds
            self._previous_timer = signal.setitimer(signal.ITIMER_REAL, tick, tick)
        return self

    def __exit__(self, kind: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        if self.active:
            signal.setitimer(signal.ITIMER_REAL, 0.0)
            signal.signal(signal.SIGALRM,
                          self._previous if self._previous is not None else signal.SIG_DFL)
            if self._previous_timer[0] > 0:
                signal.setitimer(signal.ITIMER_REAL, *self._previous_timer)

    def _read(self) -> int:
        if self.progress is None:
            return 0
        try:
            return int(self.progress())
        except Exception:  # the emulator is gone: nothing to compare with
            return -1

    def _tick(self, signum: int, frame: Any) -> None:
        if self._fired:  # already raised once: let the playing code unwind
            return
        now = time.monotonic()
        seen = self._read()
        if seen != self.last_seen:
            self.last_seen, self.last_moved = seen, now
            if self.heartbeat is not None:
                self.heartbeat(now)
        step, episode = self.limits.step_seconds, self.limits.episode_seconds
        if step is not None and self.progress is not None and now - self.last_moved >= step:
            self._fired = True
            raise EpisodeTimeout(limit_message(self.step_name, step, self.step_option))
        if episode is not None and now - self.started >= episode:
            self._fired = True
            raise EpisodeTimeout(limit_message("the episode", episode, EPISODE_OPTION))


T = TypeVar("T")


def within_step_limit(limits: TimeLimits, what: str, make: Callable[[], T],
                      heartbeat: Callable[[float], None] | None = None) -> T:
    """``make()`` (building the agent, whose perceiver's factory is a plugin's code) held to
    the step limit like one step; :class:`~pct_core.errors.EpisodeTimeoutError` past it."""
    try:
        with Watchdog(limits, lambda: 0, heartbeat, step_name=what):
            return make()
    except EpisodeTimeout as exc:
        raise EpisodeTimeoutError(str(exc)) from None


def frame_counter(env: Any) -> Callable[[], int] | None:
    """The emulator's frame counter of ``env`` (all frames since it was made), for a watchdog;
    ``None`` for an environment without one."""
    ale = getattr(getattr(env, "unwrapped", env), "ale", None)
    return getattr(ale, "getFrameNumber", None)


def _interrupt(signum: int, frame: Any) -> None:
    raise KeyboardInterrupt


@contextmanager
def sigterm_interrupts() -> Iterator[None]:
    """Inside the block SIGTERM (``kill``, a batch system ending the job) stops the command
    as Ctrl-C does: ``finally`` blocks run, so a temporary output is removed and the file it
    would have replaced is kept; the earlier handler is put back after. Outside the main
    thread (where no handler can be set) the block runs as it is."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = signal.signal(signal.SIGTERM, _interrupt)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous)
