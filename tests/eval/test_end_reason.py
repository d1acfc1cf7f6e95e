"""Why each episode ended: the ``end_reason`` column, its counts, and files written before it."""

from __future__ import annotations

import csv
import json

from eval_support import BREAKOUT, pct_eval, rows
from support import pct_inprocess

from pct_core.evaluation.store import FIELDS, LEGACY_FIELDS


def test_each_row_says_why_its_episode_ended_and_the_summary_counts_them(tmp_path):
    out = tmp_path / "results"
    result = pct_eval(BREAKOUT, out, "--backend", "serial", episodes=2)
    assert result.returncode == 0, result.stderr
    assert list(rows(out)[0]) == list(FIELDS) and FIELDS[-1] == "end_reason"
    assert [r["end_reason"] for r in rows(out)] == ["max_frames", "max_frames"]
    summary = json.loads((out / "summary.json").read_text())
    assert summary["frozen"] == 0 and summary["frozen_episodes"] == []
    assert summary["end_reasons"] == {"game_over": 0, "frame_cap": 0, "max_frames": 2,
                                      "frozen": 0, "error": 0, "timeout": 0}
    assert "(max frames)" in result.stdout and "ended by: max frames 2" in result.stdout


def _strip_end_reason(out) -> list[dict[str, str]]:
    """Rewrite episodes.csv as pctagent 0.1.0 wrote it, without the end_reason column."""
    old = [{k: v for k, v in r.items() if k != "end_reason"} for r in rows(out)]
    with open(out / "episodes.csv", "w", newline="", encoding="utf-8") as handle:
        writer = csv.DictWriter(handle, fieldnames=LEGACY_FIELDS, lineterminator="\n")
        writer.writeheader()
        writer.writerows(old)
    return old


def test_a_file_without_the_end_reason_column_is_reported_and_resumed(tmp_path):
    out = tmp_path / "results"
    assert pct_eval(BREAKOUT, out, "--backend", "serial", episodes=2).returncode == 0
    old = _strip_end_reason(out)
    assert (out / "episodes.csv").read_text().splitlines()[0] == ",".join(LEGACY_FIELDS)

    report = pct_inprocess("report", str(out))
    assert report.returncode == 0, report.stderr
    assert "| 2 |" in next(line for line in report.stdout.splitlines() if "(this run)" in line)

    again = pct_eval(BREAKOUT, out, "--backend", "serial", episodes=3)
    assert again.returncode == 0, again.stderr
    assert "2 of 3 episode(s) already finished, 1 to play" in again.stdout
    upgraded = rows(out)
    assert list(upgraded[0]) == list(FIELDS)
    assert [{k: r[k] for k in LEGACY_FIELDS if k != "peak_rss_mb"} for r in upgraded[:2]] == [
        {k: r[k] for k in LEGACY_FIELDS if k != "peak_rss_mb"} for r in old]
    assert [r["end_reason"] for r in upgraded] == ["max_frames"] * 3
    assert json.loads((out / "summary.json").read_text())["n"] == 3


def test_pct_run_prints_the_end_reason():
    result = pct_inprocess("run", str(BREAKOUT), "--max-frames", "600")
    assert result.returncode == 0, result.stderr
    assert "frames 600" in result.stdout and "(max frames)" in result.stdout
