"""Fault tests of `pct eval`: SIGKILL of the evaluation or of one worker mid-run, then resume.

Real subprocesses for the runs that are killed (the uninterrupted reference and the resumes
run in this process), on short real episodes (Breakout under the Machado protocol: sticky
actions make the scores differ from seed to seed, and an episode ends in game over
is cut at 5000 frames, a fraction of a second). What must hold: the workers die with the
evaluation, the results directory is never left locked, and a resume keeps every
finished episode exactly once and ends with the rows an uninterrupted run has.
"""

from __future__ import annotations

import contextlib
import json
import os
import signal
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import pytest
from eval_support import BREAKOUT, PLAYED, played, rows
from support import pct_command, pct_inprocess

pytestmark = [pytest.mark.slow(seconds=26),
              pytest.mark.skipif(not sys.platform.startswith("linux"),
                                 reason="finds the workers through /proc")]

EPISODES = 6


def eval_args(out: Path, episodes: int = EPISODES) -> list[str]:
    return ["eval", str(BREAKOUT), "--episodes", str(episodes), "--protocol", "machado",
            "--out", str(out), "--workers", "2", "--max-frames", "5000", "--no-plot",
            "--force"]  # breakout.yaml is written for frameskip 1: played at 4 on purpose


@pytest.fixture(scope="module")
def uninterrupted(tmp_path_factory):
    out = tmp_path_factory.mktemp("uninterrupted") / "results"
    result = pct_inprocess(*eval_args(out), timeout=120)
    assert result.returncode == 0, result.stderr
    return played(out)


def children_of(pid: int) -> set[int]:
    """The live processes whose parent is ``pid``."""
    found = set()
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            state = _stat(int(entry.name))
            if state is not None and state[1] == pid and state[0] != "Z":
                found.add(int(entry.name))
    return found


def _stat(pid: int) -> tuple[str, int] | None:
    """(state, parent pid) of a process, None if it is gone."""
    try:
        text = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return None
    fields = text[text.rindex(")") + 2:].split()
    return fields[0], int(fields[1])


def alive(pid: int) -> bool:
    state = _stat(pid)
    return state is not None and state[0] != "Z"


def complete_rows(out: Path) -> int:
    """Finished rows in episodes.csv (a torn last line does not count)."""
    file = out / "episodes.csv"
    text = file.read_text() if file.exists() else ""
    return max(0, text.count("\n") - 1)


@contextlib.contextmanager
def running_eval(out: Path) -> Iterator[subprocess.Popen]:
    """`pct eval` started in its own process group, which is killed whole at the end."""
    process = subprocess.Popen([*pct_command(), *eval_args(out)], stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, text=True, start_new_session=True)
    try:
        yield process
    finally:
        try:
            os.killpg(process.pid, signal.SIGKILL)  # leaves nothing behind if a check failed
        except ProcessLookupError:
            pass
        process.communicate()


def wait_for_rows(process: subprocess.Popen, out: Path, count: int) -> None:
    deadline = time.monotonic() + 90
    while complete_rows(out) < count:
        assert process.poll() is None, process.communicate()
        assert time.monotonic() < deadline, "no rows written"
        time.sleep(0.02)


def kept_rows(out: Path) -> list[dict[str, str]]:
    """The rows a resume must keep: every complete line."""
    return rows(out)[:complete_rows(out)]


def resume_and_check(out: Path, kept: list[dict[str, str]], uninterrupted) -> None:
    resumed = pct_inprocess(*eval_args(out), timeout=120)
    assert resumed.returncode == 0, resumed.stderr
    assert "Traceback" not in resumed.stderr
    finished = sum(1 for r in kept if r["status"] == "ok")
    assert f"{finished} of {EPISODES} episode(s) already finished" in resumed.stdout
    after = rows(out)
    assert after[:len(kept)] == kept  # nothing already written is lost or rewritten
    ok = [int(r["episode"]) for r in after if r["status"] == "ok"]
    assert sorted(ok) == list(range(EPISODES))  # every episode finished exactly once
    assert latest_played(out) == uninterrupted  # the same scores as an uninterrupted run


def latest_played(out: Path) -> list[tuple[str, ...]]:
    """The played columns of each episode's last row (its result), by episode."""
    latest = {int(r["episode"]): tuple(r[k] for k in PLAYED) for r in rows(out)}
    return [latest[episode] for episode in sorted(latest)]


def test_sigkill_of_the_evaluation_takes_its_workers_and_resume_completes(tmp_path,
                                                                         uninterrupted):
    out = tmp_path / "results"
    with running_eval(out) as process:
        wait_for_rows(process, out, 2)
        workers = children_of(process.pid)
        if complete_rows(out) >= EPISODES - 1:
            pytest.skip("the evaluation nearly finished before it could be killed")
        assert workers, "the evaluation had no worker processes"
        process.kill()
        process.wait(timeout=30)
        deadline = time.monotonic() + 5
        while any(alive(w) for w in workers) and time.monotonic() < deadline:
            time.sleep(0.05)
        assert not [w for w in workers if alive(w)], "workers outlived the evaluation"
    kept = kept_rows(out)
    assert 2 <= len(kept) < EPISODES
    resume_and_check(out, kept, uninterrupted)
    assert played(out) == uninterrupted  # no error rows: a SIGKILL loses no episode's result


def test_sigkill_of_one_worker_records_its_episode_and_resume_replays_it(tmp_path,
                                                                        uninterrupted):
    out = tmp_path / "results"
    with running_eval(out) as process:
        wait_for_rows(process, out, 1)
        # Half an episode later both workers are in the middle of one (killed just as it
        # reports, a worker loses nothing: then no error row is expected).
        time.sleep(float(rows(out)[0]["wall_seconds"]) / 2)
        workers = sorted(children_of(process.pid))
        if complete_rows(out) >= EPISODES - 2 or not workers:
            pytest.skip("the evaluation nearly finished before a worker could be killed")
        os.kill(workers[0], signal.SIGKILL)
        stdout, stderr = process.communicate(timeout=120)
    assert "Traceback" not in stderr
    recorded = rows(out)
    assert sorted({int(r["episode"]) for r in recorded}) == list(range(EPISODES))
    failed = [r for r in recorded if r["status"] == "error"]
    # The episode the worker was playing is recorded as an error (exit 1) and the run goes on
    # with a fresh worker; if the worker had just reported its episode, nothing is lost (exit 0).
    assert [r["error"] for r in failed] in ([], ["worker process died (killed by SIGKILL)"])
    assert process.returncode == (1 if failed else 0), stderr
    assert not children_of(process.pid)
    resume_and_check(out, recorded, uninterrupted)


def test_two_evaluations_started_at_once_on_a_new_directory_never_mix(tmp_path):
    """One makes the directory; the other is refused in one line (busy, or another run)."""
    for trial in range(3):
        out = tmp_path / f"results{trial}"
        command = [*pct_command(), "eval", str(BREAKOUT), "--episodes", "1", "--protocol",
                   "paper", "--out", str(out), "--max-frames", "300", "--backend", "serial",
                   "--no-plot"]
        processes = [subprocess.Popen([*command, "--seed", str(seed)], stdout=subprocess.PIPE,
                                      stderr=subprocess.PIPE, text=True) for seed in (0, 5)]
        outcomes = [(p.wait(timeout=120), p.communicate()[1]) for p in processes]
        assert sorted(code for code, _ in outcomes) == [0, 2], outcomes
        winner = [seed for seed, (code, _) in zip((0, 5), outcomes) if code == 0][0]
        refusal = next(err for code, err in outcomes if code == 2).strip()
        assert "Traceback" not in refusal and refusal.count("\n") == 0, refusal
        assert ("in use by another pct eval (process " in refusal
                or f"holds another evaluation (seed {winner} here" in refusal), refusal
        manifest = json.loads((out / "run.json").read_text())
        assert manifest["seed"] == winner
        assert [r["seed"] for r in rows(out)] == [str(winner)]
        assert not [p.name for p in out.iterdir() if p.name.endswith(".tmp")]

