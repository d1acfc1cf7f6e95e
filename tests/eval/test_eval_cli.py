"""`pct eval` as a user runs it: the real emulator, short episodes; in this process, and as a
subprocess where the process is the point (Ctrl-C, a module shadowed on PYTHONPATH)."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import time

import pytest
from eval_support import (
    BREAKOUT,
    crashy_spec,
    one_line_error,
    pct_eval,
    played,
    rows,
    shadow_module,
)
from support import pct_command, pct_inprocess

from pct_core.play.runner import noop_count

pytestmark = pytest.mark.slow(seconds=21)


@pytest.fixture(scope="module")
def serial_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("serial") / "results"
    result = pct_eval(BREAKOUT, out, "--backend", "serial", plot=True)
    assert result.returncode == 0, result.stderr
    return out, result


def test_serial_run_records_every_episode_with_its_seed_and_no_op_start(serial_run):
    out, result = serial_run
    recorded = rows(out)
    assert [int(r["episode"]) for r in recorded] == [0, 1, 2, 3]
    for r in recorded:
        assert r["status"] == "ok" and r["error"] == ""
        assert int(r["seed"]) == int(r["episode"])
        assert int(r["noops"]) == noop_count(int(r["seed"]), 30)  # the paper's 0-30 no-ops
        assert int(r["frames"]) == 1200
        assert "pctagent=" in r["versions"] and "ale-py=" in r["versions"]
    assert len({r["spec_hash"] for r in recorded}) == 1
    summary = json.loads((out / "summary.json").read_text())
    scores = [float(r["score"]) for r in recorded]
    assert summary["n"] == 4 and summary["mean"] == pytest.approx(sum(scores) / 4)
    assert summary["perfect_score"] == 864 and summary["perfect_fraction"] == 0.0
    assert summary["ci95"][0] <= summary["mean"] <= summary["ci95"][1]
    assert summary["env_id"] == "BreakoutNoFrameskip-v4" and summary["noop_max"] == 30
    assert (out / "scores.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "episode 3 (seed 3): score" in result.stdout  # plain lines when not a terminal
    assert f"pct run {out / 'spec.yaml'} --seed" in result.stdout


def serial_reference(out):
    """A serial run of the same episodes made now (a plugin edited since would change scores)."""
    result = pct_eval(BREAKOUT, out, "--backend", "serial")
    assert result.returncode == 0, result.stderr
    return played(out)


def test_two_workers_give_the_same_episodes_as_serial(tmp_path):
    out = tmp_path / "pool"
    result = pct_eval(BREAKOUT, out, "--workers", "2")
    assert result.returncode == 0, result.stderr
    assert played(out) == serial_reference(tmp_path / "serial")
    assert len({r["worker"] for r in rows(out)}) == 2


def test_pct_run_replays_one_episode_alone(tmp_path):
    out = tmp_path / "results"
    assert pct_eval(BREAKOUT, out, "--workers", "2", episodes=3).returncode == 0
    episode = rows(out)[2]
    result = pct_inprocess("run", str(out / "spec.yaml"), "--seed", episode["seed"])
    assert result.returncode == 0, result.stderr
    assert (f"seed {episode['seed']}  score {float(episode['score']):g}  "
            f"frames {episode['frames']}  lives lost {episode['lives_lost']}") in result.stdout


def test_resume_skips_finished_episodes(tmp_path):
    out = tmp_path / "results"
    first = pct_eval(BREAKOUT, out, "--backend", "serial", episodes=2)
    assert first.returncode == 0, first.stderr
    before = rows(out)
    again = pct_eval(BREAKOUT, out, "--backend", "serial", episodes=3)
    assert again.returncode == 0, again.stderr
    assert "2 of 3 episode(s) already finished, 1 to play" in again.stdout
    after = rows(out)
    assert after[:2] == before and [r["episode"] for r in after] == ["0", "1", "2"]
    done = pct_eval(BREAKOUT, out, "--backend", "serial", episodes=3)
    assert done.returncode == 0 and len(rows(out)) == 3
    assert json.loads((out / "summary.json").read_text())["n"] == 3


def test_a_torn_last_row_is_dropped_and_replayed(tmp_path):
    out = tmp_path / "results"
    assert pct_eval(BREAKOUT, out, "--backend", "serial", episodes=2).returncode == 0
    whole = played(out)
    text = (out / "episodes.csv").read_text()
    (out / "episodes.csv").write_text(text[:-25])  # killed in the middle of writing a row
    result = pct_eval(BREAKOUT, out, "--backend", "serial", episodes=2)
    assert result.returncode == 0, result.stderr
    assert "dropped a partly written last row" in result.stderr
    assert played(out) == whole


@pytest.mark.parametrize("args, message", [
    (["--protocol", "machado", "--force"],
     "holds another evaluation (protocol 'paper' here, 'machado' now"),
    (["--seed", "5"], "holds another evaluation (seed 0 here, 5 now)"),
])
def test_a_foreign_directory_is_refused(serial_run, args, message):
    out, _ = serial_run
    base = ["eval", str(BREAKOUT), "--episodes", "4", "--out", str(out), "--max-frames", "1200"]
    if "--protocol" not in args:
        base += ["--protocol", "paper"]
    result = pct_inprocess(*base, *args)
    assert result.returncode == 2
    assert message in one_line_error(result)


def test_a_run_without_the_frame_cap_is_refused_in_words(serial_run):
    out, _ = serial_run
    result = pct_inprocess("eval", str(BREAKOUT), "--episodes", "4", "--out", str(out),
                           "--protocol", "paper")
    assert result.returncode == 2
    assert ("holds another evaluation (max frames 1200 here, none (no frame cap) now)"
            in one_line_error(result))


def test_a_different_spec_is_refused(serial_run, write_yaml):
    out, _ = serial_run
    other = write_yaml(BREAKOUT.read_text().replace("gain: 0.5", "gain: 0.4"))
    result = pct_eval(other, out)
    assert result.returncode == 2
    assert "holds another evaluation (spec hash" in one_line_error(result)


@pytest.mark.parametrize("damage, message", [
    ({"run.json": "{not json"}, "run.json: corrupt"),
    ({"run.json": '{"format": "something-else"}'}, "not a pctagent-eval/1 manifest"),
    ({"episodes.csv": "a,b,c\n1,2,3\n"}, "episodes.csv: corrupt: the header is not"),
    ({"row": "0,0,ok,lots,"}, "episodes.csv:2: corrupt row (score is 'lots', not a number)"),
    ({"row": "0,7,ok,1.0,"}, "episodes.csv:2: corrupt row (seed 7 is not 0 + episode 0)"),
])
def test_a_corrupt_directory_is_refused(serial_run, tmp_path, damage, message):
    out = tmp_path / "results"
    out.mkdir()
    for name in ("run.json", "episodes.csv"):
        (out / name).write_bytes((serial_run[0] / name).read_bytes())
    for name, text in damage.items():
        if name == "row":
            lines = (out / "episodes.csv").read_text().splitlines(keepends=True)
            fields = lines[1].split(",")
            fields[:4] = text.rstrip(",").split(",")
            lines[1] = ",".join(fields)
            (out / "episodes.csv").write_text("".join(lines))
        else:
            (out / name).write_text(text)
    result = pct_eval(BREAKOUT, out)
    assert result.returncode == 2
    assert message in one_line_error(result)


def test_a_directory_that_is_not_a_results_directory_is_refused(tmp_path):
    (tmp_path / "notes.txt").write_text("mine")
    result = pct_eval(BREAKOUT, tmp_path)
    assert result.returncode == 2
    assert "is not empty and has no run.json" in one_line_error(result)
    assert (tmp_path / "notes.txt").read_text() == "mine" and len(list(tmp_path.iterdir())) == 1
    file_out = pct_eval(BREAKOUT, tmp_path / "notes.txt")
    assert "is a file, not a directory" in one_line_error(file_out)


def test_a_directory_in_use_by_another_evaluation_is_refused(serial_run, tmp_path):
    fcntl = pytest.importorskip("fcntl", reason="no advisory file locks on this platform")
    out = tmp_path / "results"
    out.mkdir()
    for name in ("run.json", "episodes.csv"):
        (out / name).write_bytes((serial_run[0] / name).read_bytes())
    with open(out / ".lock", "a+") as held:
        fcntl.flock(held.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
        held.write("4242\n")
        held.flush()
        result = pct_eval(BREAKOUT, out)
    assert result.returncode == 2
    assert "in use by another pct eval (process 4242)" in one_line_error(result)
    assert rows(out) == rows(serial_run[0])


@pytest.mark.parametrize("args, message", [
    (["--episodes", "0", "--protocol", "paper"],
     "argument --episodes: expected a whole number from 1 to 100000, got 0"),
    (["--episodes", "2", "--protocol", "atari"], "argument --protocol: invalid choice: 'atari'"),
    (["--episodes", "2"], "the following arguments are required: --protocol"),
    (["--episodes", "2", "--protocol", "paper", "--workers", "0"],
     "argument --workers: expected a whole number >= 1, got 0"),
    (["--episodes", "2", "--protocol", "paper", "--backend", "dask"],
     "argument --backend: invalid choice: 'dask'"),
    (["--episodes", "2", "--protocol", "paper", "--address", "ray://x:10001"],
     "--address is for --backend ray"),
    (["--episodes", "2", "--protocol", "paper", "--backend", "serial", "--workers", "2"],
     "--backend serial plays in this process: --workers must be 1"),
])
def test_bad_arguments_are_one_line_errors(tmp_path, args, message):
    result = pct_inprocess("eval", str(BREAKOUT), "--out", str(tmp_path / "r"), *args)
    assert result.returncode == 2
    assert message in result.stderr
    assert result.stderr.strip().count("\n") == 0, result.stderr
    assert not (tmp_path / "r").exists()


def test_a_missing_spec_is_a_one_line_error(tmp_path):
    result = pct_inprocess("eval", "no-such.yaml", "--episodes", "1", "--protocol", "paper",
                           "--out", str(tmp_path / "r"))
    assert result.returncode == 2
    assert result.stderr.strip() == "no-such.yaml: (top level): file not found"


def test_machado_protocol_plays_the_v5_env_with_all_18_actions(tmp_path):
    out = tmp_path / "results"  # breakout.yaml is written for frameskip 1: --force plays it
    result = pct_eval(BREAKOUT, out, "--backend", "serial", "--force", protocol="machado",
                      episodes=2)
    assert result.returncode == 0, result.stderr
    assert "ALE/Breakout-v5 (frameskip 4, repeat_action_probability 0.25, full_action_space " \
           "True), 18 actions, no no-op starts" in result.stdout
    for r in rows(out):
        assert r["status"] == "ok" and r["noops"] == "0"
        assert int(r["frames"]) == 4 * int(r["steps"])  # frameskip 4


def test_a_crashed_episode_becomes_an_error_row_and_is_retried_on_resume(crashy_site, tmp_path):
    spec, token = crashy_spec(tmp_path, "raise")
    out = tmp_path / "results"
    env = {"PYTHONPATH": str(crashy_site)}
    result = pct_eval(spec, out, "--workers", "2", env=env, episodes=3)
    assert result.returncode == 1
    failed = [r for r in rows(out) if r["status"] == "error"]
    assert len(failed) == 1 and len(rows(out)) == 3
    assert failed[0]["error"].endswith("failed at step 30: "
                                       "RuntimeError: crashy perception failed on purpose")
    assert "pct-crashy=0.0.1" in failed[0]["versions"]
    assert "1 episode(s) failed" in result.stderr and "Traceback" not in result.stderr
    assert json.loads((out / "summary.json").read_text())["errors"] == 1
    again = pct_eval(spec, out, "--workers", "2", env=env, episodes=3)  # token taken: no crash
    assert again.returncode == 0, again.stderr
    assert "2 of 3 episode(s) already finished, 1 to play" in again.stdout
    assert len(rows(out)) == 4 and rows(out)[-1]["status"] == "ok"
    assert json.loads((out / "summary.json").read_text())["n"] == 3


def test_in_process_pct_sees_a_pythonpath_plugin_only_while_it_runs(crashy_site):
    """pct_inprocess (tests/support.py) gives `pct` the PYTHONPATH a new process would have, and
    afterwards forgets the plugin's modules and path, so the next run is a new process again."""
    import sys

    listed = pct_inprocess("plugins", env={"PYTHONPATH": str(crashy_site)})
    assert listed.returncode == 0, listed.stderr
    assert "perception 'crashy'" in listed.stdout
    assert str(crashy_site) not in sys.path and "pct_crashy" not in sys.modules
    alone = pct_inprocess("plugins")
    assert alone.returncode == 0 and "crashy" not in alone.stdout


def test_a_killed_worker_costs_only_its_episode(crashy_site, tmp_path):
    spec, token = crashy_spec(tmp_path, "kill")
    out = tmp_path / "results"
    result = pct_eval(spec, out, "--workers", "2", env={"PYTHONPATH": str(crashy_site)},
                      episodes=4)
    assert result.returncode == 1
    recorded = rows(out)
    assert sorted(int(r["episode"]) for r in recorded) == [0, 1, 2, 3]
    failed = [r for r in recorded if r["status"] == "error"]
    assert [r["error"] for r in failed] == ["worker process died (killed by SIGKILL)"]


def test_interrupting_keeps_finished_episodes_and_resume_completes(tmp_path):
    out = tmp_path / "results"
    command = [*pct_command(), "eval", str(BREAKOUT), "--episodes", "4", "--protocol", "paper",
               "--out", str(out), "--max-frames", "1200", "--workers", "1"]
    process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                               text=True, start_new_session=True)
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline:
        text = (out / "episodes.csv").read_text() if (out / "episodes.csv").exists() else ""
        if text.count("\n") >= 2:  # header and one finished episode
            break
        time.sleep(0.02)
    os.killpg(process.pid, signal.SIGINT)  # Ctrl-C reaches the whole process group
    stdout, stderr = process.communicate(timeout=60)
    kept = rows(out)
    if process.returncode == 0:  # finished before the signal landed; nothing to check
        pytest.skip("the evaluation finished before it could be interrupted")
    assert process.returncode == 130, stderr
    assert "pct eval: interrupted" in stderr and "Traceback" not in stderr
    assert 1 <= len(kept) < 4 and all(r["status"] == "ok" for r in kept)
    resumed = pct_eval(BREAKOUT, out, "--workers", "2")
    assert resumed.returncode == 0, resumed.stderr
    assert f"{len(kept)} of 4 episode(s) already finished" in resumed.stdout
    after = rows(out)
    assert after[:len(kept)] == kept
    assert sorted(int(r["episode"]) for r in after) == [0, 1, 2, 3]
    assert all(r["status"] == "ok" for r in after)


def test_without_matplotlib_the_histogram_is_skipped_and_nothing_else_fails(tmp_path):
    out = tmp_path / "results"
    result = pct_eval(BREAKOUT, out, "--backend", "serial", episodes=1, plot=True,
                      env=shadow_module(tmp_path, "matplotlib"), process=True)
    assert result.returncode == 0, result.stderr
    assert "matplotlib is not installed, so the score histogram was skipped" in result.stderr
    assert not (out / "scores.png").exists()
    assert (out / "summary.json").exists() and len(rows(out)) == 1


def test_without_ray_the_ray_backend_is_a_one_line_error(tmp_path):
    result = pct_eval(BREAKOUT, tmp_path / "r", "--backend", "ray",
                      env=shadow_module(tmp_path, "ray"), process=True)
    assert result.returncode == 2
    assert "--backend ray needs Ray, which is not installed" in one_line_error(result)
    assert "pip install 'pctagent[ray]'" in result.stderr
    assert not (tmp_path / "r").exists()


