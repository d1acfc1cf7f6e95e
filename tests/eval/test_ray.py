"""Ray as a tested engine, on a real Ray cluster that every command joins with ``--address``, as
a cluster beyond one machine is joined: `pct tune` scores as on local processes, `pct eval`
plays the same episodes as serially (and, without an address, on a Ray of its own started
beside the cluster), and a task past its episode limit is cancelled while the others play.

The module starts the cluster once (``ray start --head --block``, its own GCS and raylet on a
free port) with the crashing test plugin on its PYTHONPATH, so that the cluster's workers find
the plugin as the workers of a real cluster find what is installed on its nodes. One start
instead of one per test: a Ray's start-up costs about 7 CPU-seconds on this machine. (A Ray
that `pct` starts itself, a killed worker and a killed driver: test_ray_faults.py, a module of
its own so that the suite's workers run the two at once.)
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

ray = pytest.importorskip("ray", reason="Ray is not installed (pip install 'pctagent[ray]')")

from pct_core.evaluation.ray_session import _processes_of  # noqa: E402

pytestmark = pytest.mark.slow(seconds=50)

START_SECONDS = 120.0
"""How long the cluster is given to accept connections (a loaded 2-core machine: tens of s)."""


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


def _session_of(pid: int) -> str | None:
    """The name of the Ray session the process ``pid`` started (Ray names it after it)."""
    root = Path(os.environ.get("RAY_TMPDIR") or "/tmp") / "ray"
    found = [p.name for p in root.glob(f"session_*_{pid}") if not p.is_symlink()]
    return found[0] if found else None


@pytest.fixture(scope="module")
def cluster(tmp_path_factory, crashy_site):
    """The address of a Ray cluster of 2 CPUs whose workers see the crashing plugin."""
    port = _free_port()
    path = os.pathsep.join(filter(None, [str(crashy_site), os.environ.get("PYTHONPATH")]))
    log = tmp_path_factory.mktemp("ray-head") / "head.log"
    # (Ray 2.59 and later start a cluster only with an authentication token, which every node
    # and driver then needs: the suite's own, tests/conftest.py.)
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
        _forget_address(port)


def _forget_address(port: int) -> None:
    """Remove the address `ray start` left for later drivers to find, if it is this cluster's
    (a stopped ``--block`` head leaves it: a plain ``ray.init()`` then tried to join the dead
    cluster, the user's own scripts included)."""
    current = Path(os.environ.get("RAY_TMPDIR") or "/tmp") / "ray" / "ray_current_cluster"
    try:
        if current.read_text().strip().endswith(f":{port}"):
            current.unlink()
    except OSError:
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


def test_eval_on_a_ray_cluster_and_on_its_own_ray_gives_the_same_episodes_as_serial(
        tmp_path, cluster):
    """`pct eval --backend ray` joining the cluster, and without an address while the cluster
    runs on the same machine: that one starts a Ray of its own (Ray's default would join the
    cluster, and refuse the run's number of CPUs). Both play what the serial backend plays."""
    runs = {"cluster": ["--address", cluster], "own": [], "serial": None}
    for name, where in runs.items():
        backend = ["--backend", "serial"] if where is None else ["--backend", "ray", "--workers",
                                                                 "2", *where]
        result = pct_eval(BREAKOUT, tmp_path / name, *backend, env={"RAY_ADDRESS": ""})
        assert result.returncode == 0, (name, result.stderr)
        assert not ray.is_initialized()
    assert played(tmp_path / "cluster") == played(tmp_path / "own") == played(tmp_path / "serial")


def test_a_ray_task_past_its_episode_limit_is_cancelled_and_the_others_play(tmp_path, cluster,
                                                                          crashy_site):
    """The perceiver hangs deaf to the worker's own watchdog (as native code would): the driver
    cancels the task at the episode limit, records a timeout row, and plays the rest. The limit
    counts from the task's start, which it reports once its worker is set up (the plugin's
    imports, the spec, the ROM load: more than 15 s on this 2-core machine under load, when
    they counted), so it measures the 1,200-frame episode alone. It runs last: the cancelled
    worker is killed, and the cluster starts another."""
    spec, _ = crashy_spec(tmp_path, "deaf")
    out = tmp_path / "results"
    result = pct_eval(spec, out, "--backend", "ray", "--workers", "2", "--step-timeout", "0",
                      "--episode-timeout", "8", "--address", cluster, episodes=3, timeout=240,
                      env={"PYTHONPATH": str(crashy_site)})
    assert result.returncode == 1, result.stderr
    assert "Traceback" not in result.stderr
    recorded = rows(out)
    assert sorted(int(r["episode"]) for r in recorded) == [0, 1, 2]
    timed_out = [r for r in recorded if r["end_reason"] == "timeout"]
    assert len(timed_out) == 1, recorded
    assert timed_out[0]["error"].startswith("Ray task cancelled: the episode took longer")
    assert sum(r["status"] == "ok" for r in recorded) == 2
