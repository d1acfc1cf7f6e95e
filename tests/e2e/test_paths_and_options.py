"""Bad paths and options: one line, exit 2, before any episode is played (issue 10, items 7, 10).

The commands run in this process (a subprocess where the process is the point: a pipe on
standard input or output, a full device as standard output). The commands that play are given
full-length episodes (no --max-frames) where the point is that they fail before playing: if
they played first they would run into the time limit (which ends the test process).
"""

from __future__ import annotations

import subprocess
import tempfile
from pathlib import Path

import pytest
from support import ALE_BANNER, HIERARCHIES, one_line_error, pct_command, pct_inprocess

from pct_core.play.runner import noop_count

BREAKOUT = str(HIERARCHIES / "breakout.yaml")
QUICK = 60
"""Seconds within which a refused command must have ended (a whole episode takes longer)."""


def _refuses_new_files(directory: Path) -> bool:
    try:
        with tempfile.TemporaryFile(dir=directory):
            return False
    except OSError:
        return True


@pytest.fixture
def unwritable(tmp_path):
    """A directory in which this user cannot create files."""
    directory = tmp_path / "read-only"
    directory.mkdir()
    directory.chmod(0o555)
    try:
        if _refuses_new_files(directory):
            yield directory
            return
        # The superuser ignores permission bits; a read-only system directory does the job.
        for candidate in (Path("/sys"), Path("/proc")):
            if candidate.is_dir() and _refuses_new_files(candidate):
                yield candidate
                return
        pytest.skip("no directory refuses new files to this user")
    finally:
        directory.chmod(0o755)


@pytest.fixture(scope="module")
def trace_file(tmp_path_factory):
    out = tmp_path_factory.mktemp("trace") / "trace.csv"
    result = pct_inprocess("trace", BREAKOUT, "--max-frames", "60", "--out", str(out))
    assert result.returncode == 0, result.stderr
    return out


def commands(trace: Path) -> dict[str, list[str]]:
    """Each command that writes --out, with what it needs before --out."""
    return {
        "eval": ["eval", BREAKOUT, "--episodes", "1", "--protocol", "paper", "--no-plot"],
        "record-mp4": ["record", BREAKOUT], "record-gif": ["record", BREAKOUT],
        "trace": ["trace", BREAKOUT], "plot": ["plot", str(trace)], "draw": ["draw", BREAKOUT],
    }


NAMES = {"eval": "results", "record-mp4": "video.mp4", "record-gif": "video.gif",
         "trace": "trace.csv", "plot": "signals.png", "draw": "tree.dot"}


BELOW_READ_ONLY = {"eval", "trace"}
"""Outputs whose directory must be made in the read-only one; the others go straight in it."""


@pytest.mark.parametrize("command", sorted(NAMES))
def test_an_output_in_a_read_only_directory_is_refused_before_playing(command, unwritable,
                                                                      trace_file):
    where = unwritable / "sub" if command in BELOW_READ_ONLY else unwritable
    out = where / NAMES[command]
    result = pct_inprocess(*commands(trace_file)[command], "--out", str(out), timeout=QUICK)
    line = one_line_error(result)
    what = "cannot create" if command in BELOW_READ_ONLY else f"cannot write in {unwritable}"
    assert line.startswith(f"pct {command.split('-')[0]}: error: --out {out}: {what}"), line
    assert not out.exists()


@pytest.mark.parametrize("command", ["eval", "record-mp4"])
def test_an_output_below_a_file_is_refused(command, tmp_path, trace_file):
    blocker = tmp_path / "notes.txt"
    blocker.write_text("mine")
    out = blocker / "sub" / NAMES[command]
    result = pct_inprocess(*commands(trace_file)[command], "--out", str(out), timeout=QUICK)
    assert one_line_error(result).endswith(f"--out {out}: {blocker} is a file, not a directory")
    assert blocker.read_text() == "mine"


def test_eval_into_an_existing_file_is_refused(tmp_path, trace_file):
    blocker = tmp_path / "notes.txt"
    blocker.write_text("mine")
    result = pct_inprocess(*commands(trace_file)["eval"], "--out", str(blocker), timeout=QUICK)
    assert one_line_error(result).endswith(f"--out {blocker}: is a file, not a directory")
    assert blocker.read_text() == "mine"


@pytest.mark.parametrize("command", ["record-mp4"])
def test_an_output_that_is_a_directory_is_refused(command, tmp_path, trace_file):
    out = tmp_path / NAMES[command]
    out.mkdir()
    result = pct_inprocess(*commands(trace_file)[command], "--out", str(out), timeout=QUICK)
    assert one_line_error(result).endswith(f"--out {out}: is a directory; give a file name")


def test_a_device_or_a_huge_file_as_input_is_refused_at_once(tmp_path):
    huge = tmp_path / "huge.yaml"
    huge.write_text("# " + "x" * (2 * 1024 * 1024) + "\n")
    result = pct_inprocess("validate", "/dev/zero", timeout=QUICK)
    assert one_line_error(result) == "/dev/zero: (top level): a device or socket, not a YAML file"
    result = pct_inprocess("validate", str(huge), timeout=QUICK)
    assert one_line_error(result) == (f"{huge}: (top level): {huge.stat().st_size} bytes, "
                                      "larger than the 1 MiB a YAML file may have")
    result = pct_inprocess("plot", "/dev/zero", "--out", str(tmp_path / "p.png"), timeout=QUICK)
    assert one_line_error(result) == ("pct plot: error: /dev/zero: a device or socket, not a "
                                      "trace file")


def test_validate_reads_a_spec_from_a_pipe():
    result = subprocess.run([*pct_command(), "validate", "/dev/stdin"],
                            input=Path(BREAKOUT).read_text(), capture_output=True, text=True,
                            timeout=QUICK)
    assert result.returncode == 0, result.stderr
    assert "/dev/stdin: ok" in result.stdout


def test_noop_max_has_the_bounds_of_the_spec():
    result = pct_inprocess("run", BREAKOUT, "--noop-max", "100000000", timeout=QUICK)
    assert one_line_error(result) == (
        "pct run: error: argument --noop-max: expected a whole number from 0 to 1000, "
        "got 100000000 (see 'pct run --help')")


def test_the_no_op_start_stops_at_max_frames():
    seed = 2
    assert noop_count(seed, 1000) > 100
    result = pct_inprocess("run", BREAKOUT, "--seed", str(seed), "--noop-max", "1000",
                           "--max-frames", "100", timeout=QUICK)
    assert result.returncode == 0, result.stderr
    assert f"seed {seed}  score 0  frames 100  " in result.stdout


def test_trace_to_a_closed_pipe_ends_quietly():
    """`pct trace --out - | head -1`: the reader goes away; no error, like any Unix filter."""
    process = subprocess.Popen([*pct_command(), "trace", BREAKOUT, "--max-frames", "5000",
                                "--out", "-"], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                               text=True)
    header = process.stdout.readline()
    process.stdout.close()
    stderr = process.stderr.read()
    code = process.wait(timeout=QUICK)
    assert header.startswith("step,frame,action")
    assert code == 141, stderr  # 128 + SIGPIPE, what a shell shows for `yes | head -1`
    assert [line for line in stderr.splitlines() if not line.startswith(ALE_BANNER)] == []


@pytest.mark.parametrize("args", [["run", str(HIERARCHIES / "kaboom-objects.yaml"),
                                   "--max-frames", "20"],
                                  ["schema"]])
def test_standard_output_on_a_full_disk_is_a_one_line_error(args):
    """Issue 25 (12): `pct run > /dev/full` ended in an `OSError: [Errno 28]` traceback. The
    process is the point here (its own standard output is the full device)."""
    with open("/dev/full", "w") as full:
        result = subprocess.run([*pct_command(), *args], stdout=full, stderr=subprocess.PIPE,
                                text=True, timeout=QUICK)
    lines = [line for line in result.stderr.splitlines() if not line.startswith(ALE_BANNER)]
    assert result.returncode == 1
    assert lines == [f"pct {args[0]}: error: standard output: No space left on device"]
