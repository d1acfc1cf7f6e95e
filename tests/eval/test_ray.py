"""Ray as a tested engine (issue 25), on real Ray clusters.

A cluster that every command joins with ``--address``, as a cluster beyond one machine is
joined: `pct tune` scores as on local processes, `pct eval` plays the same episodes as
serially, and a task past its episode limit is cancelled while the others play. The module
starts it once (``ray start --head --block``, its own GCS and raylet on a free port) with the
crashing test plugin on its PYTHONPATH, so that its workers find the plugin as the workers of a
real cluster find what is installed on its nodes: one start instead of one per test (a Ray
start-up costs about 7 CPU-seconds on this machine).

A Ray that `pct` starts itself (no address), while that cluster runs on the same machine: a
killed worker costs nothing, and a killed driver leaves no Ray process behind once the resume
ends. The driver that is killed is a real subprocess; the resume runs in this process.
"""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest
from eval_support import BREAKOUT, crashy_spec, pct_eval, played, rows
from support import pct_command, pct_inprocess

ray = pytest.importorskip("ray", reason="Ray is not installed (pip install 'pctagent[ray]')")

from pct_core.evaluation.ray_session import _processes_of  # noqa: E402

pytestmark = pytest.mark.slow(seconds=80)

START_SECONDS = 120.0
"""How long the cluster is given to accept connections (a loaded 2-core machine: tens of s)."""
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


def _free_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


def _answers(port: int) -> bool:
    try:
        with socket.create_connection(("127.0.0.1", port), timeout=1):
            return True
    except OSError:
        return False


@pytest.fixture(scope="module")
def cluster(tmp_path_factory, crashy_site):
    """The address of a Ray cluster of 2 CPUs whose workers see the crashing plugin."""
    port = _free_port()
    path = os.pathsep.join(filter(None, [str(crashy_site), os.environ.get("PYTHONPATH")]))
    log = tmp_path_factory.mktemp("ray-head") / "head.log"
    with open(log, "w") as sink:
        head = subprocess.Popen(
            [str(Path(sys.executable).with_name("ray")), "start", "--head", "--block",
             f"--port={port}", "--num-cpus=2", "--include-dashboard=false",
             "--disable-usage-stats"],
            env={**os.environ, "PYTHONPATH": path, "RAY_ADDRESS": ""}, stdout=sink,
            stderr=subprocess.STDOUT, start_new_session=True)
    try:
        deadline = time.monotonic() + START_SECONDS
        while not _answers(port):
            assert head.poll() is None and time.monotonic() < deadline, log.read_text()
            time.sleep(0.2)
        yield f"127.0.0.1:{port}"
    finally:
        session = _session_of(head.pid)
        session = session.name if session else None
        head.send_signal(signal.SIGTERM)  # --block: stops what it started, then exits
        try:
            head.wait(timeout=60)
        except subprocess.TimeoutExpired:
            os.killpg(head.pid, signal.SIGKILL)
            head.wait()
        for pid in _processes_of(session) if session else []:  # whatever outlived it
            try:
                os.kill(pid, signal.SIGKILL)
            except ProcessLookupError:
                pass


def test_tune_on_a_ray_cluster_scores_as_on_local_processes(tmp_path, cluster, capsys):
    """`pct tune --backend ray --address` (in-process): the same trial scores as the process
    backend, and the command leaves Ray as it found it (not connected)."""
    pytest.importorskip("optuna", reason="pct tune needs optuna (pip install 'pctagent[tune]')")
    from pct_core.cli import main

    args = ["tune", str(BREAKOUT.parent / "kaboom-objects.yaml"), "--protocol", "spec",
            "--episodes", "2", "--trials", "2", "--max-frames", "600", "--no-bar",
            "--param", "units.position.gain=0.1:0.3"]
    scores = {}
    for backend, where in (("ray", ["--address", cluster]), ("process", [])):
        out = tmp_path / backend
        assert main([*args, "--backend", backend, *where, "--workers", "1", "--out",
                     str(out)]) == 0
        scores[backend] = [line.split(",")[1] for line in
                           (out / "trials.csv").read_text().splitlines()[1:]]
    capsys.readouterr()
    assert scores["ray"] == scores["process"] and len(scores["ray"]) == 2
    assert not ray.is_initialized()  # the connection tune opened is closed


def test_eval_on_a_ray_cluster_gives_the_same_episodes_as_serial(tmp_path, cluster):
    out = tmp_path / "results"
    result = pct_eval(BREAKOUT, out, "--backend", "ray", "--workers", "2", "--address", cluster)
    assert result.returncode == 0, result.stderr
    serial = tmp_path / "serial"
    reference = pct_eval(BREAKOUT, serial, "--backend", "serial")
    assert reference.returncode == 0, reference.stderr
    assert played(out) == played(serial)
    assert not ray.is_initialized()


@pytest.mark.skipif(not Path("/proc").is_dir(), reason="needs /proc to see processes")
def test_a_killed_ray_worker_is_retried_and_a_killed_driver_leaves_nothing(tmp_path, cluster):
    """Started while the module's `ray start` cluster runs: the drivers start Ray of their
    own (Ray's default would join that cluster and refuse their number of CPUs)."""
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


def test_a_ray_task_past_its_episode_limit_is_cancelled_and_the_others_play(tmp_path, cluster,
                                                                          crashy_site):
    """The perceiver hangs deaf to the worker's own watchdog (as native code would): the driver
    cancels the task at the episode limit, records a timeout row, and plays the rest. The limit
    counts from the task's start (its first yield), not its submission, so a fresh Ray
    worker's start-up does not count against it; what does (the worker's imports of the plugin,
    the ROM load, the first episode) took longer than 8 s on this 2-core machine with two
    Ray clusters and other jobs running, so the limit is 15 s. It runs last: the cancelled
    worker is killed, and the cluster starts another."""
    spec, _ = crashy_spec(tmp_path, "deaf")
    out = tmp_path / "results"
    result = pct_eval(spec, out, "--backend", "ray", "--workers", "2", "--step-timeout", "0",
                      "--episode-timeout", "15", "--address", cluster, episodes=3, timeout=180,
                      env={"PYTHONPATH": str(crashy_site)})
    assert result.returncode == 1, result.stderr
    assert "Traceback" not in result.stderr
    recorded = rows(out)
    assert sorted(int(r["episode"]) for r in recorded) == [0, 1, 2]
    timed_out = [r for r in recorded if r["end_reason"] == "timeout"]
    assert len(timed_out) == 1, recorded
    assert timed_out[0]["error"].startswith("Ray task cancelled: the episode took longer")
    assert sum(r["status"] == "ok" for r in recorded) == 2
