"""Ray as a tested engine (issue 25): a killed worker costs nothing, a killed driver leaves no
Ray process behind once the resume ends. Real local Ray clusters; the drivers that are killed,
or whose Ray workers must find a plugin through PYTHONPATH, are real subprocesses, the others
run in this process."""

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

pytestmark = pytest.mark.slow(seconds=65)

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
    return set(root.glob("session_*")) if root.is_dir() else set()


@pytest.mark.skipif(not Path("/proc").is_dir(), reason="needs /proc to see processes")
def test_a_killed_ray_worker_is_retried_and_a_killed_driver_leaves_nothing(tmp_path):
    out = tmp_path / "results"
    before = _sessions()
    driver = _eval(out)
    try:
        # a worker playing an episode: kill it; Ray plays that episode again
        assert _wait_for(lambda: any("ray::_ray_play" in c for c in _commands().values())), \
            driver.communicate(timeout=5)
        worker = next(p for p, c in _commands().items() if "ray::_ray_play" in c)
        os.kill(worker, signal.SIGKILL)
        # then the driver itself, once its first episode is recorded
        rows = out / "episodes.csv"
        assert _wait_for(lambda: rows.exists() and len(rows.read_text().splitlines()) >= 2)
        driver.send_signal(signal.SIGKILL)
        driver.wait(timeout=30)
    finally:
        if driver.poll() is None:
            driver.kill()
    (session,) = _sessions() - before
    # (the killed driver's Ray is left running; another pctagent starting a local Ray meanwhile,
    # e.g. a test on another worker, may already have stopped it, and may still be running its
    # own)
    resume = pct_inprocess("eval", str(BREAKOUT), *EPISODES, "--backend", "ray", "--workers",
                           "1", "--out", str(out), env={"RAY_ADDRESS": ""}, timeout=300)
    assert resume.returncode == 0, resume.stderr
    assert _processes_of(session.name) == []  # the orphans were stopped
    for new in _sessions() - before - {session}:
        if new.name.endswith(f"_{os.getpid()}"):  # the resume's (a session is named after the
            assert _processes_of(new.name) == []  # process that started it): it ended with it
    serial = tmp_path / "serial"
    reference = pct_eval(BREAKOUT, serial, "--backend", "serial", "--max-frames", FRAMES,
                         episodes=3)
    assert reference.returncode == 0, reference.stderr
    assert played(out) == played(serial)


def test_tune_on_a_local_ray_scores_as_on_local_processes(tmp_path, monkeypatch, capsys):
    """`pct tune --backend ray` (in-process): the same trial scores as the process backend."""
    pytest.importorskip("optuna", reason="pct tune needs optuna (pip install 'pctagent[tune]')")
    from pct_core.cli import main

    monkeypatch.setenv("RAY_ADDRESS", "")
    args = ["tune", str(BREAKOUT.parent / "kaboom-objects.yaml"), "--protocol", "spec",
            "--episodes", "2", "--trials", "2", "--max-frames", "600", "--no-bar",
            "--param", "units.position.gain=0.1:0.3"]
    scores = {}
    for backend in ("ray", "process"):
        out = tmp_path / backend
        assert main([*args, "--backend", backend, "--workers", "1", "--out", str(out)]) == 0
        scores[backend] = [line.split(",")[1] for line in
                           (out / "trials.csv").read_text().splitlines()[1:]]
    capsys.readouterr()
    assert scores["ray"] == scores["process"] and len(scores["ray"]) == 2
    assert not ray.is_initialized()  # the session tune started is over


def test_a_ray_task_past_its_episode_limit_is_cancelled_and_the_others_play(tmp_path,
                                                                          crashy_site):
    """The perceiver hangs deaf to the worker's own watchdog (as native code would): the driver
    cancels the task at the episode limit, records a timeout row, and plays the rest. The limit
    counts from the task's start (its first yield), not its submission, so a fresh Ray
    worker's start-up does not count against it; what does (the worker's imports of the plugin,
    the ROM load, the first episode) took longer than 8 s on this 2-core machine with two
    Ray clusters and other jobs running, so the limit is 15 s."""
    from eval_support import crashy_spec, rows

    site = crashy_site
    spec, _ = crashy_spec(tmp_path, "deaf")
    out = tmp_path / "results"
    result = pct_eval(spec, out, "--backend", "ray", "--workers", "2", "--step-timeout", "0",
                      "--episode-timeout", "15", episodes=3, timeout=180,
                      env={"PYTHONPATH": str(site), "RAY_ADDRESS": ""}, process=True)
    assert result.returncode == 1, result.stderr
    assert "Traceback" not in result.stderr
    recorded = rows(out)
    assert sorted(int(r["episode"]) for r in recorded) == [0, 1, 2]
    timed_out = [r for r in recorded if r["end_reason"] == "timeout"]
    assert len(timed_out) == 1, recorded
    assert timed_out[0]["error"].startswith("Ray task cancelled: the episode took longer")
    assert sum(r["status"] == "ok" for r in recorded) == 2
