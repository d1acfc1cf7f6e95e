"""Where episodes are played: in this process, in a pool of local processes, or as Ray tasks.

Every backend takes the same work (a plan and a list of ``(episode, seed)``)
and hands each finished row to ``emit`` in the calling process, in the order
the episodes finish. Results do not depend on the backend or the number of
workers (see :mod:`pct_core.evaluation.episode`).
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
from collections.abc import Callable
from typing import Any

from pct_core.errors import UsageError
from pct_core.evaluation.episode import EpisodePlayer, error_row, one_line, play_cached
from pct_core.evaluation.plan import EvalPlan

Emit = Callable[[dict[str, Any]], None]
Task = tuple[int, int]

BACKENDS = ("process", "ray", "serial")


Prepared = tuple[Any, str] | None
"""What the plan's agent kind prepares (a hierarchy's checked spec) and the versions string."""


def run_serial(plan: EvalPlan, todo: list[Task], emit: Emit, prepared: Prepared = None) -> None:
    """Play the episodes one after the other in this process."""
    player = EpisodePlayer(plan, prepared)
    try:
        for index, seed in todo:
            emit(player.play(index, seed))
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
                 prepared: Prepared, parent_pid: int) -> None:
    die_with_parent(parent_pid)
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # the parent handles Ctrl-C and stops us
    signal.signal(signal.SIGTERM, signal.SIG_DFL)  # not the parent's handler: just stop
    player = EpisodePlayer(plan, prepared)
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
    def __init__(self, ctx: Any, plan: EvalPlan, prepared: Prepared) -> None:
        self.conn, child = ctx.Pipe()
        # A forked worker inherits the parent's checked spec; a spawned one checks it again.
        if ctx.get_start_method() != "fork":
            prepared = None
        self.proc = ctx.Process(target=_worker_main, args=(plan, child, prepared, os.getpid()),
                                daemon=True,
                                name="pct-eval-worker")
        self.proc.start()
        child.close()
        self.task: Task | None = None

    def give(self, task: Task) -> None:
        self.task = task
        try:
            self.conn.send(task)
        except OSError:  # it died meanwhile: its sentinel fires and the task becomes an error row
            pass

    def stop(self) -> None:
        try:
            self.conn.send(None)
        except OSError:
            pass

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


def run_processes(plan: EvalPlan, todo: list[Task], emit: Emit, workers: int,
                  prepared: Prepared = None) -> None:
    """A pool of ``workers`` local processes, one episode at a time each.

    A worker that dies (killed, out of memory, a crash in native code) costs only
    the episode it was playing: that episode becomes an error row and a fresh
    worker takes its place.
    """
    ctx = _context()
    pending = deque(todo)
    pool = [_Worker(ctx, plan, prepared) for _ in range(min(workers, len(pending)))]
    interrupted = False
    try:
        for worker in pool:
            worker.give(pending.popleft())
        while any(w.task is not None for w in pool):
            busy = [w for w in pool if w.task is not None]
            ready = set(mp.connection.wait([w.conn for w in busy] + [w.proc.sentinel for w in busy]))
            for position, worker in enumerate(pool):
                if worker.task is None or not (worker.conn in ready or worker.proc.sentinel in ready):
                    continue
                task = worker.task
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
                    if not worker.proc.is_alive():  # died right after reporting
                        worker.conn.close()
                        if not pending:
                            continue
                        worker = pool[position] = _Worker(ctx, plan, prepared)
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
                if pending:
                    pool[position] = replacement = _Worker(ctx, plan, prepared)
                    replacement.give(pending.popleft())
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
RAY_MISSING = ("--backend ray needs Ray, which is not installed here; install it with "
               "pip install 'pctagent[ray]' (or use --backend process)")


def _ray_play(plan: EvalPlan, index: int, seed: int) -> dict[str, Any]:
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    return play_cached(plan, index, seed)


def import_ray() -> Any:
    try:
        import ray
    except ImportError:
        raise UsageError(RAY_MISSING) from None
    return ray


def run_ray(plan: EvalPlan, todo: list[Task], emit: Emit, workers: int | None,
            address: str | None) -> None:
    """The same episodes as Ray tasks, on a local Ray or the cluster at ``address``/RAY_ADDRESS.

    Every node must have pctagent and the spec's perception plugin installed.
    At most ``workers`` episodes run at a time (default: the cluster's CPUs).
    """
    from pct_core.evaluation.ray_session import RaySession

    with RaySession(address, workers) as ray:
        _run_ray_tasks(ray, plan, todo, emit, workers)


RAY_RETRIES = 2
"""Times Ray plays an episode again when its worker process dies (killed, out of memory, a lost
node); an exception inside the episode is not retried: it is the episode's error row."""


def _run_ray_tasks(ray: Any, plan: EvalPlan, todo: list[Task], emit: Emit,
                   workers: int | None) -> None:
    """Keep at most ``workers`` (default: the cluster's CPUs) episodes in flight; emit each row."""
    capacity = workers or max(1, int(ray.cluster_resources().get("CPU", 1)))
    remote = ray.remote(num_cpus=1, max_retries=RAY_RETRIES)(_ray_play)
    plan_ref = ray.put(plan)
    pending = deque(todo)
    inflight: dict[Any, Task] = {}
    try:
        while pending or inflight:
            while pending and len(inflight) < capacity:
                task = pending.popleft()
                inflight[remote.remote(plan_ref, *task)] = task
            done, _ = ray.wait(list(inflight), num_returns=1)
            for ref in done:
                index, seed = inflight.pop(ref)
                try:
                    row = ray.get(ref)
                except Exception as exc:  # a worker lost more often than retried: its error
                    row = error_row(plan, index, seed, f"Ray task failed: {one_line(exc)}")
                emit(row)
    finally:
        for ref in inflight:
            try:
                ray.cancel(ref, force=True)
            except Exception:
                pass
