"""Starting Ray for `pct eval` / `pct tune`, and cleaning up after a driver that was killed.

``ray.init(address="local")`` starts a local Ray (a GCS server, a raylet and a few monitors)
as children of the driver. When the driver ends normally, ``ray.shutdown()`` stops
them; when it is killed (SIGKILL, the OOM killer) they stay behind, holding memory and CPUs.
So each local Ray that pctagent starts is marked: a file ``pctagent-driver`` in the Ray
session's directory holds the driver's process id. The next pctagent that starts a local Ray
first stops the processes of every marked session whose driver is gone (found by the session's
name in their command line). Sessions pctagent did not start (``ray start --head``, another
program's) carry no mark and are never touched.
"""

from __future__ import annotations

import contextlib
import logging
import os
import signal
import sys
import tempfile
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from pct_core.errors import UsageError, exception_line
from pct_core.paths import pid_alive

RAY_MISSING = ("--backend ray needs Ray, which is not installed here; install it with "
               "pip install 'pctagent[ray]' (or use --backend process)")


def import_ray() -> Any:
    try:
        import ray
    except ImportError:
        raise UsageError(RAY_MISSING) from None
    return ray


@contextlib.contextmanager
def _quiet_stderr() -> Iterator[None]:
    """Standard error (the file descriptor, which native code writes to) sent to nowhere: a
    failure to start or reach Ray is reported in one line, not among Ray's own log lines."""
    try:
        sys.stderr.flush()
        saved = os.dup(2)
    except (OSError, ValueError):  # no real stderr: nothing to quieten
        yield
        return
    try:
        with open(os.devnull, "wb") as devnull:
            os.dup2(devnull.fileno(), 2)
        yield
    finally:
        os.dup2(saved, 2)
        os.close(saved)


MARK = "pctagent-driver"
"""The file in a Ray session directory that says which pctagent process started it."""


def _ray_root() -> Path:
    """Where local Ray keeps its sessions (``RAY_TMPDIR``, else ``/tmp/ray``)."""
    return Path(os.environ.get("RAY_TMPDIR") or Path(tempfile.gettempdir())) / "ray"


def _processes_of(session: str) -> list[int]:
    """Process ids of a Ray session (Linux ``/proc``; elsewhere none): those whose command line
    names it, and those holding a file open in its directory (Ray's agents rename their process
    to ``ray::DashboardAgent`` and the like, but keep their logs open there)."""
    found = []
    proc = Path("/proc")
    if not proc.is_dir():
        return found
    me = os.getpid()
    marker = f"/{session}/"
    for entry in proc.iterdir():
        if not entry.name.isdigit() or int(entry.name) == me:
            continue
        try:
            command = (entry / "cmdline").read_bytes()
        except OSError:
            continue
        if session.encode() in command or _holds_open_in(entry, marker):
            found.append(int(entry.name))
    return found


def _holds_open_in(entry: Path, marker: str) -> bool:
    """Whether the process of ``/proc/PID`` has a file open whose path contains ``marker``."""
    try:
        descriptors = list((entry / "fd").iterdir())
    except OSError:  # gone, or not ours to look at
        return False
    for fd in descriptors:
        try:
            if marker in os.readlink(fd):
                return True
        except OSError:
            continue
    return False


def reap_orphans(root: Path | None = None) -> list[int]:
    """Stop the processes of the local Ray sessions pctagent started whose driver is gone;
    return their process ids."""
    root = root or _ray_root()
    stopped: list[int] = []
    try:
        marks = sorted(root.glob(f"session_*/{MARK}"))
    except OSError:
        return stopped
    for mark in marks:
        try:
            pid = int(mark.read_text(encoding="utf-8").split()[0])
        except (OSError, ValueError, IndexError):
            continue
        if pid_alive(pid):
            continue
        pids = _processes_of(mark.parent.name)
        stopped.extend(pids)
        for sig in (signal.SIGTERM, signal.SIGKILL):
            for p in pids:
                try:
                    os.kill(p, sig)
                except OSError:
                    pass
            deadline = time.monotonic() + 3.0
            while any(pid_alive(p) for p in pids) and time.monotonic() < deadline:
                time.sleep(0.05)
            pids = [p for p in pids if pid_alive(p)]
            if not pids:
                break
        try:
            mark.unlink()
        except OSError:
            pass
    return stopped


def _mark_session(ray: Any) -> Path | None:
    """Mark the local session this process just started (None if Ray does not say where it
    is: then nothing can be reaped later, and nothing else changes)."""
    try:
        session = Path(ray._private.worker.global_worker.node.get_session_dir_path())
        mark = session / MARK
        mark.write_text(f"{os.getpid()}\n", encoding="utf-8")
        return mark
    except Exception:
        return None


CONNECT_SECONDS = 10.0
"""How long a cluster address is given to accept a connection before it is given up."""


def check_reachable(address: str) -> None:
    """Raise a one-line UsageError if ``HOST:PORT`` (or ``ray://HOST:PORT``) accepts no TCP
    connection within :data:`CONNECT_SECONDS`.

    Why: ``ray.init`` retries an address nobody listens on for minutes (past 120 s in the
    audit) before it fails; "auto" and other forms are left to Ray.
    """
    import socket

    rest = address.split("://", 1)[1] if address.startswith("ray://") else address
    host, _, port = rest.rpartition(":")
    if not host or not port.isdigit():
        return
    try:
        with socket.create_connection((host.strip("[]"), int(port)), timeout=CONNECT_SECONDS):
            pass
    except (OSError, ValueError, OverflowError) as exc:
        reason = exc.strerror if isinstance(exc, OSError) and exc.strerror else str(exc) or \
            type(exc).__name__
        raise UsageError(f"--address {address}: no Ray cluster answers there ({reason}); start "
                         "one (ray start --head) or give its address") from None


class RaySession:
    """Ray, started (or joined) for one command: ``with RaySession(address, workers) as ray:``.

    Joins the cluster at ``address`` (or ``RAY_ADDRESS``), else starts a local Ray of
    ``workers`` CPUs after reaping the local sessions of killed pctagent drivers; does nothing
    when Ray is already initialised in this process. Stops what it started on exit.
    """

    def __init__(self, address: str | None, workers: int | None) -> None:
        self.address = address or os.environ.get("RAY_ADDRESS") or None
        self.workers = workers
        self.started = False
        self.mark: Path | None = None

    def __enter__(self) -> Any:
        ray = import_ray()
        if ray.is_initialized():
            return ray
        options: dict[str, Any] = {"include_dashboard": False, "log_to_driver": False,
                                   "logging_level": logging.ERROR}

        if self.address is not None:
            check_reachable(self.address)
        if self.address is None:
            reap_orphans()
            if self.workers:
                options["num_cpus"] = self.workers
        # "local": a Ray of its own. Ray's default (no address) joins the newest `ray start`
        # cluster of this machine, where the run's num_cpus is refused; that cluster is joined
        # with --address auto or its address.
        try:
            with _quiet_stderr():  # Ray's C++ core warns there while it retries a cluster
                ray.init(address=self.address or "local", **options)
        except Exception as exc:
            where = f"the Ray cluster at {self.address}" if self.address else "a local Ray"
            raise UsageError(f"cannot start or reach {where}: {exception_line(exc)}") from None
        self.started = True
        if self.address is None:
            self.mark = _mark_session(ray)
        return ray

    def __exit__(self, *exc: object) -> None:
        if not self.started:
            return
        import_ray().shutdown()
        if self.mark is not None:
            try:
                self.mark.unlink()
            except OSError:
                pass
