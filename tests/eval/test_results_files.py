"""Damaged results files: one-line refusals naming the file, the row or key; strict JSON out."""

from __future__ import annotations

import csv
import json

import pytest
from eval_support import BREAKOUT, one_line_error, pct_eval, rows
from support import pct_inprocess

from pct_core.evaluation.store import EPISODES, FIELDS, MAX_ERROR_CHARS, RowWriter, parse_row


@pytest.fixture(scope="module")
def finished_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("finished") / "results"
    result = pct_eval(BREAKOUT, out, "--backend", "serial", episodes=2)
    assert result.returncode == 0, result.stderr
    return out


def damaged_copy(source, target, *, row_field=None, value=None, manifest=None):
    target.mkdir()
    for name in ("run.json", EPISODES):
        (target / name).write_bytes((source / name).read_bytes())
    if row_field is not None:
        lines = (target / EPISODES).read_text().splitlines(keepends=True)
        fields = lines[2].split(",")
        fields[FIELDS.index(row_field)] = value
        lines[2] = ",".join(fields)
        (target / EPISODES).write_text("".join(lines))
    if manifest is not None:
        data = json.loads((target / "run.json").read_text())
        data.update(manifest)
        for key in [k for k, v in manifest.items() if v is KeyError]:
            del data[key]
        (target / "run.json").write_text(json.dumps(data))
    return target


DAMAGE = [
    ({"row_field": "error", "value": "x" * 200_000},
     "episodes.csv:3: corrupt row (field larger than field limit (131072))"),
    ({"row_field": "score", "value": "nan"},
     "episodes.csv:3: corrupt row (score is 'nan', not a finite number)"),
    ({"row_field": "wall_seconds", "value": "inf"},
     "episodes.csv:3: corrupt row (wall_seconds is 'inf', not a finite number)"),
    ({"manifest": {"seed": "zero"}},
     "run.json: corrupt: key 'seed' is \"zero\", not a whole number >= 0"),
    ({"manifest": {"max_frames": 0}},
     "run.json: corrupt: key 'max_frames' is 0, not a whole number >= 1 or null"),
    ({"manifest": {"env_kwargs": [1]}},
     "run.json: corrupt: key 'env_kwargs' is [1], not a mapping"),
    ({"manifest": {"spec_hash": KeyError}}, "run.json: corrupt: no key 'spec_hash' (a string)"),
]


@pytest.mark.parametrize("damage, message", DAMAGE, ids=[
    "huge-field", "nan-score", "inf-seconds", "seed-string", "max-frames-0", "env-kwargs-list",
    "no-spec-hash"])
def test_report_and_resume_refuse_a_damaged_results_directory(finished_run, tmp_path, damage,
                                                              message):
    out = damaged_copy(finished_run, tmp_path / "results", **damage)
    before = {name: (out / name).read_bytes() for name in ("run.json", EPISODES)}
    report = pct_inprocess("report", str(out))
    assert report.returncode == 2
    assert f"{out}/{message}" in one_line_error(report)
    resume = pct_eval(BREAKOUT, out, "--backend", "serial", episodes=2)
    assert resume.returncode == 2
    assert f"{out}/{message}" in one_line_error(resume)
    assert {name: (out / name).read_bytes() for name in before} == before  # nothing touched


def test_summary_json_is_strict_json(finished_run):
    def refuse(constant):
        raise AssertionError(f"{constant} in summary.json")
    summary = json.loads((finished_run / "summary.json").read_text(), parse_constant=refuse)
    assert summary["n"] == 2 and summary["mean"] == pytest.approx(
        sum(float(r["score"]) for r in rows(finished_run)) / 2)


def test_a_huge_error_message_is_cut_so_the_row_can_be_read_back(tmp_path):
    file = tmp_path / EPISODES
    row = {"episode": 0, "seed": 0, "status": "error", "wall_seconds": 0.5,
           "error": "boom " * 100_000, "spec_hash": "h"}
    with RowWriter(file) as writer:
        written = writer.write(row)
    assert len(written.error) == MAX_ERROR_CHARS and written.error.endswith("...")
    with open(file, newline="") as handle:
        (read,) = list(csv.DictReader(handle))
    assert parse_row(read) == written


@pytest.mark.parametrize("link, message", [
    ("/dev/full", "episodes.csv: a device, socket or pipe, not a results file"),
    ("self", "episodes.csv: cannot read: Too many levels of symbolic links"),
], ids=["device", "self-link"])
def test_a_results_file_that_links_to_a_device_or_to_itself_is_one_line(finished_run, tmp_path,
                                                                       capsys, link, message):
    """Issue 25 (1, 13): `episodes.csv -> /dev/full` made `pct eval` read without end (24 GB
    resident); a self-referencing link showed 0 episodes and exit 0. In-process."""
    from pct_core.cli import main

    out = damaged_copy(finished_run, tmp_path / "results")
    (out / EPISODES).unlink()
    (out / EPISODES).symlink_to(out / EPISODES if link == "self" else link)
    for command in (["report", str(out)],
                    ["eval", str(BREAKOUT), "--protocol", "paper", "--episodes", "2", "--backend",
                     "serial", "--no-plot", "--max-frames", "1200", "--out", str(out)]):
        assert main(command) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and f"{out}/{message}" in err[0], err
    assert (out / EPISODES).is_symlink()  # nothing replaced


def test_the_spec_copy_of_a_several_axes_hierarchy_loads_again(tmp_path, capsys):
    """DIR/spec.yaml of a spec with actuator axes dumped the one-axis keys beside `axes`, which
    the loader refuses: the printed replay command failed."""
    from support import HIERARCHIES

    from pct_core.cli import main

    out = tmp_path / "r"
    assert main(["eval", str(HIERARCHIES / "bowling.yaml"), "--protocol", "paper", "--episodes",
                 "1", "--max-frames", "200", "--backend", "serial", "--no-plot", "--out",
                 str(out)]) == 0
    capsys.readouterr()
    assert main(["validate", str(out / "spec.yaml")]) == 0
    assert main(["run", str(out / "spec.yaml"), "--seed", "0", "--max-frames", "200"]) == 0
