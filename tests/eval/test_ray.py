"""Ray as a tested engine: `pct tune` on a local Ray scores as on local processes, and a task
past its episode limit is cancelled while the others play. Real local Ray clusters; the driver
whose Ray workers must find a plugin through PYTHONPATH is a real subprocess. (A killed worker
and a killed driver: test_ray_faults.py.)"""

from __future__ import annotations

import pytest
from eval_support import BREAKOUT, pct_eval

ray = pytest.importorskip("ray", reason="Ray is not installed (pip install 'pctagent[ray]')")

pytestmark = pytest.mark.slow(seconds=40)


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
