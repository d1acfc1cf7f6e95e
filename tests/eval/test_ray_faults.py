"""Ray as a tested engine (issue 25): a killed worker costs nothing, a killed driver leaves no
Ray process behind once the resume ends. A real local Ray cluster; the driver that is killed is
a real subprocess, the resume runs in this process. (The other Ray tests are in test_ray.py:
two modules, so that the two workers of the suite can run them at the same time.)"""

from __future__ import annotations

import os
import signal
import subprocess
import time
from pathlib import Path

import pytest
from eval_support import BREAKOUT, pct_eval, played
from support import pct_command, pct_inprocess

ray = pytest.importorskip("ray", reason="Ray is not installed (pip install 'pctagent[ray]')")

from pct_core.evaluation.ray_session import _processes_of  # noqa: E402

pytestmark = pytest.mark.slow(seconds=30)

FRAMES = "6000"
"""Long enough an episode (a few seconds) to kill its worker in the middle."""
EPISODES = ["--episodes", "3", "--protocol", "paper", "--max-frames", FRAMES, "--no-plot"]


def _commands() -> dict[int, str]:
    """pid -> command line of every process (Linux /proc)."""
    found = {}
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                found[int(entry.name)] = (entry / "cmdline").read_bytes().replace(b"\0", b" ") \
                    .decode(errors="replace")
            except OSError:
                pass
    return found


def _wait_for(predicate, timeout: float = 90.0) -> bool:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if predicate():
            return True
        time.sleep(0.2)
    return False


def _eval(out: Path) -> subprocess.Popen:
    env = {**os.environ, "RAY_ADDRESS": ""}
    return subprocess.Popen([*pct_command(), "eval", str(BREAKOUT), *EPISODES, "--backend",
                             "ray", "--workers", "1", "--out", str(out)], env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def _sessions() -> set[Path]:
    root = Path(os.environ.get("RAY_TMPDIR") or "/tmp") / "ray"
    # (not session_latest: a link to the newest session, whoever started it)
    return {p for p in root.glob("session_*") if not p.is_symlink()} if root.is_dir() else set()


def _session_of(pid: int) -> Path | None:
    """The local Ray session the process ``pid`` started (Ray names a session after it)."""
    return next((s for s in _sessions() if s.name.endswith(f"_{pid}")), None)


def _playing_worker(driver: subprocess.Popen) -> int | None:
    """A worker process of ``driver``'s own Ray that is playing an episode (a test on another
    worker may be running a Ray of its own), or None."""
    session = _session_of(driver.pid)
    if session is None:
        return None
    commands = _commands()
    return next((pid for pid in _processes_of(session.name)
                 if "ray::_ray_play" in commands.get(pid, "")), None)


@pytest.mark.skipif(not Path("/proc").is_dir(), reason="needs /proc to see processes")
def test_a_killed_ray_worker_is_retried_and_a_killed_driver_leaves_nothing(tmp_path):
    out = tmp_path / "results"
    before = _sessions()
    driver = _eval(out)
    try:
        # a worker of this driver's Ray playing an episode: kill it; Ray plays that episode again
        assert _wait_for(lambda: _playing_worker(driver) is not None), \
            driver.communicate(timeout=5)
        os.kill(_playing_worker(driver), signal.SIGKILL)
        # then the driver itself, once its first episode is recorded
        rows = out / "episodes.csv"
        assert _wait_for(lambda: rows.exists() and len(rows.read_text().splitlines()) >= 2)
        driver.send_signal(signal.SIGKILL)
        driver.wait(timeout=30)
    finally:
        if driver.poll() is None:
            driver.kill()
    session = _session_of(driver.pid)
    assert session is not None and session not in before
    # (the killed driver's Ray is left running; another pctagent starting a local Ray meanwhile,
    # e.g. a test on another worker, may already have stopped it, and may still be running its
    # own)
    resume = pct_inprocess("eval", str(BREAKOUT), *EPISODES, "--backend", "ray", "--workers",
                           "1", "--out", str(out), env={"RAY_ADDRESS": ""}, timeout=300)
    assert resume.returncode == 0, resume.stderr
    assert _processes_of(session.name) == []  # the orphans were stopped
    resumed = [s for s in _sessions() - before if s.name.endswith(f"_{os.getpid()}")]
    assert len(resumed) == 1 and _processes_of(resumed[0].name) == []  # it ended with the resume
    serial = tmp_path / "serial"
    reference = pct_eval(BREAKOUT, serial, "--backend", "serial", "--max-frames", FRAMES,
                         episodes=3)
    assert reference.returncode == 0, reference.stderr
    assert played(out) == played(serial)
