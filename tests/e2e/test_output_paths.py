"""Output paths of `pct tune` and `pct new` (issue 25, item 11): a file in the way, a file as a
parent folder, a device, a 5,000-character name: one line naming the option, exit 2, nothing
written. In-process."""

from __future__ import annotations

from pathlib import Path

import pytest
from support import HIERARCHIES

from pct_core.cli import main

TUNE = ["tune", str(HIERARCHIES / "kaboom-objects.yaml"), "--protocol", "spec", "--episodes",
        "1", "--trials", "1", "--max-frames", "30", "--no-bar",
        "--param", "units.position.gain=0.1:0.3"]
NEW = ["new", "foo", "--env", "ALE/Pong-v5"]


def _bad_outputs(tmp_path: Path) -> dict[str, tuple[str, str]]:
    """Name -> (the --out given, the end of the one-line error)."""
    blocker = tmp_path / "notes.txt"
    blocker.write_text("mine", encoding="utf-8")
    long = str(tmp_path / ("x" * 5000))
    return {
        "a file": (str(blocker), "is a file, not a directory"),
        "below a file": (str(blocker / "sub"), f"{blocker} is a file, not a directory"),
        "a device": ("/dev/full", "is a file, not a directory"),
        "a long name": (long, f"({len(long)} characters): File name too long"),
    }


@pytest.mark.parametrize("case", ["a file", "below a file", "a device", "a long name"])
@pytest.mark.parametrize("command", ["tune", "new"])
def test_a_bad_output_directory_is_one_line(tmp_path, capsys, command, case):
    out, ending = _bad_outputs(tmp_path)[case]
    args = (TUNE if command == "tune" else NEW) + ["--out", out]
    if command == "new" and case in ("a file", "a device"):
        ending = "exists and is not an empty directory"
    assert main(args) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1, err
    assert err[0].startswith(f"pct {command}: error: --out "), err
    assert err[0].endswith(ending), err
    assert (tmp_path / "notes.txt").read_text(encoding="utf-8") == "mine"


def test_a_tune_study_that_is_a_file_is_one_line(tmp_path, capsys):
    blocker = tmp_path / "study"
    blocker.write_text("mine", encoding="utf-8")
    assert main(TUNE + ["--out", str(tmp_path / "out"), "--study", str(blocker)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err == [f"pct tune: error: --study {blocker}: is a file, not a directory"]
