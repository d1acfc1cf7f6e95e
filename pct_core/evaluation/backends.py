"""Where episodes are played: in this process, in a pool of local processes, or as Ray tasks.

Every backend is a :class:`Backend` in :data:`BACKENDS`: it takes the same work
(a plan and a list of ``(episode, seed)``) and hands each finished row to
``emit`` in the calling process, in the order the episodes finish. Results do
not depend on the backend or the number of workers (see
:mod:`pct_core.evaluation.episode`). Each enforces the time limits of play
(:mod:`pct_core.limits`): in the playing process always, and from outside
where it can (a local worker that stopped is killed; a Ray task past its
episode limit is cancelled); a timed-out episode is a ``timeout`` row and its
worker is replaced.
"""

from __future__ import annotations

import ctypes
import multiprocessing as mp
import multiprocessing.connection
import os
import signal
import sys
import threading
import time
from collections import deque
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from typing import Any, Protocol

from pct_core.errors import UsageError
from pct_core.evaluation.episode import (EpisodePlayer, cached_player, error_row, one_line,
                                         play_cached)
from pct_core.evaluation.plan import EvalPlan
from pct_core.evaluation.ray_session import RaySession, import_ray
from pct_core.limits import (
    DEFAULT_LIMITS,
    EPISODE_OPTION,
    STEP_OPTION,
    TIMEOUT,
    TimeLimits,
    limit_message,
)

Emit = Callable[[dict[str, Any]], None]
Task = tuple[int, int]

Prepared = tuple[Any, str] | None
"""What the plan's agent kind prepares (a hierarchy's checked spec) and the versions string."""


@dataclass(frozen=True)
class Work:
    """What every backend is given: the plan, the episodes to play, where rows go, the limits."""

    plan: EvalPlan
    todo: list[Task]
    emit: Emit
    workers: int | None = 1
    address: str | None = None
    prepared: Prepared = None
    limits: TimeLimits = DEFAULT_LIMITS


class Backend(Protocol):
    """One way of playing a :class:`Work`; registered by name in :data:`BACKENDS`."""

    name: str
    summary: str

    def check(self) -> None:
        """Raise a one-line UsageError if this backend cannot run here (before anything runs)."""

    def describe(self, workers: int | None, episodes: int) -> str:
        """Where the episodes will play, for the command's first line."""

    def run(self, work: Work) -> None:
        """Play every episode of ``work``, handing each row to ``work.emit``."""


class SerialBackend:
    name = "serial"
    summary = "one after the other in this process"

    def check(self) -> None:
        pass

    def describe(self, workers: int | None, episodes: int) -> str:
        return "this process"

    def run(self, work: Work) -> None:
        run_serial(work.plan, work.todo, work.emit, work.prepared, work.limits)


def run_serial(plan: EvalPlan, todo: list[Task], emit: Emit, prepared: Prepared = None,
               limits: TimeLimits = DEFAULT_LIMITS) -> None:
    """Play the episodes one after the other in this process.

    An episode that times out leaves a fresh player (and environment) for the next.
    """
    player = EpisodePlayer(plan, prepared, limits)
    try:
        for index, seed in todo:
            emit(player.play(index, seed))
            if player.timed_out:
                player.close()
                player = EpisodePlayer(plan, prepared, limits)
    finally:
        player.close()


# -- local process pool ------------------------------------------------------------------------
PARENT_CHECK_SECONDS = 0.5
"""Where the kernel cannot kill a worker with its parent, how often a worker looks."""


def die_with_parent(parent_pid: int) -> None:
    """End this worker as soon as ``parent_pid`` (the evaluation) dies, even by SIGKILL.

    A worker left behind would play on for nobody (and, forked, hold inherited
    descriptors). On Linux the kernel sends SIGKILL when the parent dies
    (``prctl(PR_SET_PDEATHSIG)``); elsewhere a daemon thread checks every
    :data:`PARENT_CHECK_SECONDS` whether the parent is still ours. Either way,
    a parent that died before this ran ends the worker at once.
    """
    if not _kernel_kills_with_parent():
        def watch() -> None:
            while os.getppid() == parent_pid:
                time.sleep(PARENT_CHECK_SECONDS)
            os._exit(1)
        threading.Thread(target=watch, name="pct-parent-watch", daemon=True).start()
    if os.getppid() != parent_pid:  # died between the fork and now
        os._exit(1)


PR_SET_PDEATHSIG = 1


def _kernel_kills_with_parent() -> bool:
    if not sys.platform.startswith("linux"):
        return False
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        return libc.prctl(PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0) == 0
    except (OSError, AttributeError):
        return False


def _worker_main(plan: EvalPlan, conn: multiprocessing.connection.Connection,
                 prepared: Prepared, parent_pid: int, limits: TimeLimits, beat: Any) -> None:
    die_with_parent(parent_pid)
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # the parent handles Ctrl-C and stops us
    signal.signal(signal.SIGTERM, signal.SIG_DFL)  # not the parent's handler: just stop

    def heartbeat(now: float) -> None:
        beat.value = now

    player = EpisodePlayer(plan, prepared, limits, heartbeat)
    try:
        while True:
            try:
                task = conn.recv()
            except (EOFError, OSError):
                break
            if task is None:
                break
            row = player.play(*task)
            try:
                conn.send(row)
            except OSError:  # the parent is gone: nobody to report to
                break
    finally:
        player.close()


class _Worker:
    def __init__(self, ctx: Any, plan: EvalPlan, prepared: Prepared, limits: TimeLimits) -> None:
        self.conn, child = ctx.Pipe()
        # A forked worker inherits the parent's checked spec; a spawned one checks it again.
        if ctx.get_start_method() != "fork":
            prepared = None
        self.beat = ctx.RawValue("d", time.monotonic())
        """When the worker last saw its episode make progress (monotonic seconds)."""
        self.proc = ctx.Process(target=_worker_main,
                                args=(plan, child, prepared, os.getpid(), limits, self.beat),
                                daemon=True, name="pct-eval-worker")
        self.proc.start()
        child.close()
        self.task: Task | None = None
        self.given = 0.0

    def give(self, task: Task) -> None:
        self.task = task
        self.given = self.beat.value = time.monotonic()
        try:
            self.conn.send(task)
        except OSError:  # it died meanwhile: its sentinel fires and the task becomes an error row
            pass

    def stop(self) -> None:
        try:
            self.conn.send(None)
        except OSError:
            pass

    def overdue(self, limits: TimeLimits, now: float) -> str | None:
        """Why this busy worker should be killed now, if it should: no progress seen for
        longer than the step limit, or an episode older than its limit, each with a margin
        that lets the worker's own watchdog speak first."""
        step, episode = limits.step_seconds, limits.episode_seconds
        if step is not None and now - self.beat.value > step + outside_margin(step, limits):
            return ("worker stopped responding (killed and replaced): "
                    + limit_message("a step", step, STEP_OPTION))
        if episode is not None and now - self.given > episode + outside_margin(episode, limits):
            return ("worker killed and replaced: "
                    + limit_message("the episode", episode, EPISODE_OPTION))
        return None

    def kill(self) -> None:
        self.proc.kill()
        self.proc.join(timeout=5)
        self.conn.close()

    def death(self) -> str:
        self.proc.join(timeout=5)
        code = self.proc.exitcode
        if code is not None and code < 0:
            try:
                name = signal.Signals(-code).name
            except ValueError:
                name = f"signal {-code}"
            return f"worker process died (killed by {name})"
        return f"worker process died (exit code {code})"


def _context() -> Any:
    # fork is cheap (the parent has already imported the emulator and the plugins) and safe here:
    # the parent runs no threads while workers start. Elsewhere, spawn.
    if sys.platform.startswith("linux"):
        return mp.get_context("fork")
    return mp.get_context("spawn")


OUTSIDE_MARGIN_SECONDS = 10.0
"""At most this much longer than a limit the parent waits before it stops a worker itself."""


def outside_margin(limit: float, limits: TimeLimits) -> float:
    """How long past ``limit`` the parent waits: half the limit, 1-10 s, and one watchdog tick,
    so a worker's own watchdog reports first whenever it can."""
    return min(OUTSIDE_MARGIN_SECONDS, max(1.0, limit / 2)) + limits.tick_seconds


class ProcessBackend:
    name = "process"
    summary = "a pool of local processes (default)"

    def check(self) -> None:
        pass

    def describe(self, workers: int | None, episodes: int) -> str:
        return f"{min(workers or 1, episodes)} local process(es)"

    def run(self, work: Work) -> None:
        run_processes(work.plan, work.todo, work.emit, work.workers or 1, work.prepared,
                      work.limits)


def run_processes(plan: EvalPlan, todo: list[Task], emit: Emit, workers: int,
                  prepared: Prepared = None, limits: TimeLimits = DEFAULT_LIMITS) -> None:
    """A pool of ``workers`` local processes, one episode at a time each.

    A worker that dies (killed, out of memory, a crash in native code) costs only
    the episode it was playing: that episode becomes an error row and a fresh
    worker takes its place. So does a worker whose episode timed out, and one
    that stopped making progress where its own watchdog cannot reach (native
    code that never returns): the parent kills it.
    """
    ctx = _context()
    pending = deque(todo)
    pool = [_Worker(ctx, plan, prepared, limits) for _ in range(min(workers, len(pending)))]
    wait_seconds = limits.tick_seconds if limits.any else None
    interrupted = False

    def replace(position: int) -> None:
        """A fresh worker in ``position``, given the next episode (none if there is none left)."""
        if pending:
            pool[position] = replacement = _Worker(ctx, plan, prepared, limits)
            replacement.give(pending.popleft())

    try:
        for worker in pool:
            worker.give(pending.popleft())
        while any(w.task is not None for w in pool):
            busy = [w for w in pool if w.task is not None]
            ready = set(mp.connection.wait([w.conn for w in busy] + [w.proc.sentinel for w in busy],
                                           timeout=wait_seconds))
            for position, worker in enumerate(pool):
                if worker.task is None:
                    continue
                task = worker.task
                if not (worker.conn in ready or worker.proc.sentinel in ready):
                    reason = worker.overdue(limits, time.monotonic())
                    if reason is not None:
                        worker.task = None
                        worker.kill()
                        emit(error_row(plan, task[0], task[1], reason, end_reason=TIMEOUT))
                        replace(position)
                    continue
                row = None
                closed = False
                try:
                    if worker.conn.poll():
                        row = worker.conn.recv()
                except (EOFError, OSError):
                    closed = True
                if row is not None:
                    worker.task = None
                    emit(row)
                    if row.get("end_reason") == TIMEOUT:  # a hung plugin may have left threads
                        worker.stop()
                        worker.proc.join(timeout=1)
                        worker.kill()
                        replace(position)
                        continue
                    if not worker.proc.is_alive():  # died right after reporting
                        worker.conn.close()
                        if not pending:
                            continue
                        worker = pool[position] = _Worker(ctx, plan, prepared, limits)
                    if pending:
                        worker.give(pending.popleft())
                    else:
                        worker.stop()
                    continue
                if not closed and worker.proc.sentinel not in ready:
                    continue
                worker.task = None
                emit(error_row(plan, task[0], task[1], worker.death()))
                worker.conn.close()
                replace(position)
    except BaseException:
        interrupted = True
        raise
    finally:
        for worker in pool:
            if interrupted:
                worker.proc.terminate()
            else:
                worker.stop()
        for worker in pool:
            worker.proc.join(timeout=0.5 if interrupted else 10)
            if worker.proc.is_alive():
                worker.proc.kill()
                worker.proc.join(timeout=1)
            worker.conn.close()


# -- Ray --------------------------------------------------------------------------------------


STARTED = "started"
"""What a Ray task yields first, once its worker is set up for the plan (spec, plugins,
environment) and the episode is about to begin: its episode limit counts from then, not from
its submission (a fresh Ray worker's start-up and a ROM load can take seconds)."""

START_SECONDS = 120.0
"""How long past its limit a task that never reports its start is given before it is
cancelled (a worker that cannot start, or a cluster with no free CPU)."""


def _ray_play(plan: EvalPlan, index: int, seed: int,
              limits: TimeLimits) -> Iterator[str | dict[str, Any]]:
    """A Ray generator task: :data:`STARTED` once the worker is set up, then the episode's row."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    cached_player(plan, limits).warm()
    yield STARTED
    yield play_cached(plan, index, seed, limits)


class RayBackend:
    name = "ray"
    summary = "Ray tasks on a local Ray or a cluster (extra [ray])"

    def check(self) -> None:
        import_ray()

    def describe(self, workers: int | None, episodes: int) -> str:
        return f"Ray ({workers or 'all'} at a time)"

    def run(self, work: Work) -> None:
        run_ray(work.plan, work.todo, work.emit, work.workers or None, work.address,
                work.limits)


def run_ray(plan: EvalPlan, todo: list[Task], emit: Emit, workers: int | None,
            address: str | None, limits: TimeLimits = DEFAULT_LIMITS) -> None:
    """The same episodes as Ray tasks, on a local Ray or the cluster at ``address``/RAY_ADDRESS.

    Every node must have pctagent and the spec's perception plugin installed.
    At most ``workers`` episodes run at a time (default: the cluster's CPUs).
    """
    with RaySession(address, workers) as ray:
        _run_ray_tasks(ray, plan, todo, emit, workers, limits)


RAY_RETRIES = 2
"""Times Ray plays an episode again when its worker process dies (killed, out of memory, a lost
node); an exception inside the episode is not retried: it is the episode's error row."""


def _run_ray_tasks(ray: Any, plan: EvalPlan, todo: list[Task], emit: Emit,
                   workers: int | None, limits: TimeLimits = DEFAULT_LIMITS) -> None:
    """Keep at most ``workers`` (default: the cluster's CPUs) episodes in flight; emit each row.

    Each task is a generator that reports its start (:data:`STARTED`) and then its row. A task
    playing for longer than the episode limit (and a margin) is cancelled, its worker process
    killed, and recorded as a ``timeout`` row; so is one that has not started
    :data:`START_SECONDS` after that.
    """
    capacity = workers or max(1, int(ray.cluster_resources().get("CPU", 1)))
    remote = ray.remote(num_cpus=1, max_retries=RAY_RETRIES)(_ray_play)
    plan_ref = ray.put(plan)
    pending = deque(todo)
    inflight: dict[Any, Task] = {}
    submitted: dict[Any, float] = {}
    started: dict[Any, float] = {}
    episode = limits.episode_seconds
    wait_seconds = limits.tick_seconds if episode is not None else None

    def forget(generator: Any) -> tuple[int, int]:
        """Stop following a task; its (index, seed)."""
        submitted.pop(generator, None)
        started.pop(generator, None)
        return inflight.pop(generator)

    try:
        while pending or inflight:
            while pending and len(inflight) < capacity:
                task = pending.popleft()
                generator = remote.remote(plan_ref, *task, limits)
                inflight[generator], submitted[generator] = task, time.monotonic()
            ready, _ = ray.wait(list(inflight), num_returns=1, timeout=wait_seconds)
            for generator in ready:
                try:
                    value = ray.get(next(generator))
                except StopIteration:  # ended without a row (not one of our tasks' ways)
                    index, seed = forget(generator)
                    emit(error_row(plan, index, seed, "Ray task ended without a result"))
                    continue
                except Exception as exc:  # a worker lost more often than retried: its error
                    index, seed = forget(generator)
                    emit(error_row(plan, index, seed, f"Ray task failed: {one_line(exc)}"))
                    continue
                if value == STARTED:
                    started[generator] = time.monotonic()
                    continue
                forget(generator)
                emit(value)
            if episode is not None:
                now, margin = time.monotonic(), outside_margin(episode, limits)
                for generator in [g for g in inflight if _overdue(
                        now, started.get(g), submitted[g], episode + margin)]:
                    index, seed = forget(generator)
                    try:
                        ray.cancel(generator, force=True)
                    except Exception:
                        pass
                    emit(error_row(plan, index, seed, "Ray task cancelled: " + limit_message(
                        "the episode", episode, EPISODE_OPTION), end_reason=TIMEOUT))
    finally:
        for generator in inflight:
            try:
                ray.cancel(generator, force=True)
            except Exception:
                pass


def _overdue(now: float, started: float | None, submitted: float, limit: float) -> bool:
    if started is not None:
        return now - started > limit
    return now - submitted > limit + START_SECONDS


BACKENDS: dict[str, Backend] = {b.name: b for b in (ProcessBackend(), RayBackend(),
                                                   SerialBackend())}
"""Every backend by name; ``process`` is the default."""
DEFAULT_BACKEND = "process"


def backend_named(name: str) -> Backend:
    """The backend called ``name``; a one-line UsageError naming the allowed ones otherwise."""
    if name not in BACKENDS:
        raise UsageError(f"unknown backend {name!r} (allowed: {', '.join(sorted(BACKENDS))})")
    return BACKENDS[name]
