"""`pct tune` end to end on short real episodes: its outputs (in this process), and resuming a
study killed with SIGKILL (the killed run is a subprocess; the resume runs in this process)."""

from __future__ import annotations

import csv
import os
import signal
import subprocess
import time
from pathlib import Path

import pytest

from support import HIERARCHIES, ROOT, pct_command, pct_inprocess

pytestmark = pytest.mark.slow(seconds=22)

optuna = pytest.importorskip("optuna")

V5 = HIERARCHIES / "breakout-v5.yaml"
TINY = ("--protocol", "machado", "--episodes", "2", "--max-frames", "400", "--workers", "1",
        "--no-bar", "--param", "units.distance.gain=0.1:2:log",
        "--param", "actuator.dead_band=0.3:1.2")
SERIAL = ("--backend", "serial")
"""For a test whose point is not the worker processes: a trial's episodes in this process (a
process per trial costs about a second; the killed study below keeps them)."""


def _rows(out: Path) -> list[dict[str, str]]:
    with open(out / "trials.csv", newline="", encoding="utf-8") as handle:
        return list(csv.DictReader(handle))


def _finished(study_db: Path) -> list:
    storage = f"sqlite:///{study_db}"
    (summary,) = optuna.get_all_study_summaries(storage)
    study = optuna.load_study(study_name=summary.study_name, storage=storage)
    states = optuna.trial.TrialState
    return [t for t in study.get_trials() if t.state == states.COMPLETE
            or (t.state == states.FAIL and "error" in t.user_attrs)]


def test_tune_writes_the_best_spec_trials_and_curve(tmp_path):
    method = "ecoli"
    out = tmp_path / "out"
    original = V5.read_text(encoding="utf-8")
    result = pct_inprocess("tune", str(V5), *TINY, *SERIAL, "--trials", "3", "--method", method,
                           "--out", str(out))
    assert result.returncode == 0, result.stderr
    assert V5.read_text(encoding="utf-8") == original
    rows = _rows(out)
    assert [r["trial"] for r in rows] == ["0", "1", "2"]
    assert rows[0]["units.distance.gain"] == "0.5" and rows[0]["actuator.dead_band"] == "0.35"
    assert [r["episodes_spent"] for r in rows] == ["2", "4", "6"]
    best = max(float(r["score"]) for r in rows)
    assert float(rows[-1]["best_so_far"]) == best
    tuned = out / "breakout-v5-tuned.yaml"
    text = tuned.read_text(encoding="utf-8")
    assert text.startswith("# Tuned by `pct tune` from")
    assert f"Method {method}, 3 trial(s) x 2 episode(s)" in text
    assert "# Why these numbers" in text  # the original's comments are kept
    assert (out / "tune-curve.png").stat().st_size > 1000
    assert (out / "study.db").exists()
    # the tuned copy is a valid spec whose episodes score what its trial scored
    winner = next(r for r in rows if float(r["score"]) == best)
    replay = pct_inprocess("eval", str(tuned), "--protocol", "machado", "--episodes", "2",
                           "--max-frames", "400", "--workers", "1", "--no-plot",
                           "--out", str(tmp_path / "replay"))
    assert replay.returncode == 0, replay.stderr
    assert f"mean {float(winner['score']):.2f}" in replay.stdout
    assert f"best: trial {winner['trial']}, mean score {best:.2f}" in result.stdout


@pytest.mark.parametrize("method", ["tpe", "cmaes"])
def test_optuna_samplers_start_from_the_spec_and_search_the_ranges(tmp_path, method):
    out = tmp_path / "out"
    result = pct_inprocess("tune", str(V5), *TINY, *SERIAL, "--trials", "2", "--method", method,
                           "--out", str(out))
    assert result.returncode == 0, result.stderr
    rows = _rows(out)
    assert len(rows) == 2
    assert rows[0]["units.distance.gain"] == "0.5"  # trial 0: the spec's own values
    assert rows[1]["units.distance.gain"] != "0.5"
    assert 0.1 <= float(rows[1]["units.distance.gain"]) <= 2.0
    assert 0.3 <= float(rows[1]["actuator.dead_band"]) <= 1.2
    assert f"Method {method}, 2 trial(s)" in (out / "breakout-v5-tuned.yaml").read_text()


@pytest.mark.parametrize("method", ["ecoli", "tpe"])
def test_a_killed_study_resumes_without_redoing_finished_trials(tmp_path, method):
    out = tmp_path / "out"
    command = [*pct_command(), "tune", str(V5), *TINY, "--trials", "5", "--method", method,
               "--out", str(out)]
    proc = subprocess.Popen(command, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, start_new_session=True)
    try:
        for line in proc.stdout:
            if line.startswith("trial 1:"):
                break
        os.killpg(proc.pid, signal.SIGKILL)  # the run and its worker processes, mid-study
        proc.wait(timeout=30)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
    assert proc.returncode == -signal.SIGKILL
    before = _finished(out / "study.db")
    assert 2 <= len(before) < 5
    started = {t.number: t.datetime_start for t in before}

    again = pct_inprocess(*command[len(pct_command()):], timeout=120)  # the resume, in-process
    assert again.returncode == 0, again.stderr
    assert f"{len(before)} of 5 trial(s) already finished" in again.stdout
    played = [line for line in again.stdout.splitlines() if line.startswith("trial ")]
    assert len(played) == 5 - len(before)
    after = _finished(out / "study.db")
    assert len(after) == 5
    assert {t.number: t.datetime_start for t in after if t.number in started} == started
    assert len(_rows(out)) == 5
    assert f"played {5 - len(before)} trial(s) now, {len(before)} resumed" in again.stdout


def test_ctrl_c_of_a_study_says_pct_tune_and_how_to_resume(tmp_path):
    """Ctrl-C in the middle of a trial: exit 130, and every line on stderr is pct tune's (the
    trial's evaluation used to say "pct eval: ... kept in" under pct tune)."""
    out = tmp_path / "out"
    command = [*pct_command(), "tune", str(V5), *TINY, "--trials", "5", "--backend", "serial",
               "--max-frames", "4000",  # (the last one counts: a trial of about a second)
               "--out", str(out)]
    proc = subprocess.Popen(command, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, start_new_session=True)
    try:
        for line in proc.stdout:
            if line.startswith("trial 0:"):
                break
        deadline = time.monotonic() + 60  # until trial 1's evaluation has opened its results
        while time.monotonic() < deadline and len(list(out.glob("trials/*/episodes/"
                                                                 "episodes.csv"))) < 2:
            time.sleep(0.02)
        os.killpg(proc.pid, signal.SIGINT)  # Ctrl-C reaches the whole process group
        _, stderr = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
    if proc.returncode == 0:
        pytest.skip("the study finished before it could be interrupted")
    assert proc.returncode == 130, stderr
    lines = stderr.splitlines()
    assert lines and all(line.startswith("pct tune: ") for line in lines), stderr
    assert "pct tune: interrupted" in lines
