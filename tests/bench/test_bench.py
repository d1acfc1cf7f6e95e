"""`pct bench` in-process on the real emulator: the manifest's games, the table, resuming."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import pytest

from support import HIERARCHIES

from pct_core.bench.manifest import load_manifest
from pct_core.cli import main

pytestmark = pytest.mark.slow(seconds=18)

MANIFEST = HIERARCHIES / "bench.yaml"
SHORT = ("--episodes", "2", "--max-frames", "120", "--backend", "serial")
BENCH = (*SHORT, "--no-plot")


def rows(directory: Path) -> list[dict[str, str]]:
    with open(directory / "episodes.csv", newline="", encoding="utf-8") as handle:
        return list(csv.DictReader(handle))


def test_bench_writes_one_row_per_game_and_the_aggregate_then_resumes(tmp_path, capsys):
    out = tmp_path / "bench"
    games = [g.game for g in load_manifest(MANIFEST).games]
    assert {"Breakout", "Pong", "Kaboom", "LostLuggage"} <= set(games)
    # A game evaluated beforehand with `pct eval` into DIR/<Game> is resumed, not replayed.
    assert main(["eval", str(HIERARCHIES / "breakout.yaml"), "--protocol", "paper", "--seed", "0",
                 "--out", str(out / "Breakout"), "--no-plot", *SHORT]) == 0
    before = rows(out / "Breakout")
    capsys.readouterr()

    assert main(["bench", "--protocol", "paper", "--manifest", str(MANIFEST), "--out", str(out),
                 *BENCH]) == 0
    printed = capsys.readouterr().out
    assert rows(out / "Breakout") == before
    markdown = (out / "bench.md").read_text(encoding="utf-8")
    assert markdown in printed
    document = json.loads((out / "bench.json").read_text(encoding="utf-8"))
    assert [g["game"] for g in document["games"]] == games
    table = [line for line in markdown.splitlines() if line.startswith("| ")][1:]
    assert [line.split(" | ")[0].lstrip("| ").rstrip(" *") for line in table] == games
    for game in document["games"]:
        assert game["status"] == "complete", game
        assert game["ours"]["n"] == 2 and game["random_here"]["n"] == 2
        assert len(rows(out / f"{game['game']}-random")) == 2
    breakout = next(g for g in document["games"] if g["game"] == "Breakout")
    mean = breakout["ours"]["mean"]
    assert mean == sum(float(r["score"]) for r in before) / 2
    assert breakout["hns"] == (mean - 1.7) / (30.5 - 1.7)
    assert breakout["published"]["Agent57"] == 790.4 and breakout["gt_agent57"] is False
    kaboom = next(g for g in document["games"] if g["game"] == "Kaboom")
    assert not kaboom["atari57"] and kaboom["hns"] is None
    aggregate = document["aggregate"]
    atari = [g["game"] for g in document["games"] if g["atari57"]]
    assert aggregate["games"] == atari and "Breakout" in atari and "Kaboom" not in atari
    hns = sorted(g["hns"] for g in document["games"] if g["hns"] is not None)
    middle = len(hns) // 2
    assert aggregate["median"]["value"] == (hns[middle] if len(hns) % 2 else
                                            (hns[middle - 1] + hns[middle]) / 2)
    for name in ("median", "iqm", "mean"):
        low, high = aggregate[name]["ci95"]
        assert low <= aggregate[name]["value"] <= high
    for game in document["games"]:  # clearly above the random agent: the two CIs apart
        assert game["above_random_here"] == (game["ours"]["ci95"][0]
                                             > game["random_here"]["ci95"][1])
    assert aggregate["above_random_here"] == sum(1 for g in document["games"]
                                                 if g["atari57"] and g["above_random_here"])
    assert f"Across {len(atari)} of the 57 Atari-57 games" in markdown
    assert "120 emulator frames: not a full-length evaluation" in markdown

    # The same command again plays nothing, and `pct report DIR` shows the same table.
    assert main(["bench", "--protocol", "paper", "--manifest", str(MANIFEST), "--out", str(out),
                 *BENCH]) == 0
    again = capsys.readouterr().out
    assert f"played 0 episode(s) now, {4 * len(games)} already finished" in again
    assert (out / "bench.md").read_text(encoding="utf-8") == markdown
    assert main(["report", str(out)]) == 0
    assert capsys.readouterr().out == markdown

    # A failed episode (here Pong's episode 1, rewritten as a crash records it) makes the game
    # incomplete: marked so in the table and left out of the aggregate.
    recorded = rows(out / "Pong")
    recorded[1].update({key: "" for key in ("score", "noops", "frames", "steps", "lives_lost",
                                            "terminated", "truncated")})
    recorded[1].update(status="error", error="RuntimeError: crashed on purpose",
                       end_reason="error")
    with open(out / "Pong" / "episodes.csv", "w", newline="", encoding="utf-8") as handle:
        writer = csv.DictWriter(handle, fieldnames=list(recorded[0]), lineterminator="\n")
        writer.writeheader()
        writer.writerows(recorded)
    assert main(["report", str(out)]) == 0
    text = capsys.readouterr().out
    pong = next(line for line in text.splitlines() if line.startswith("| Pong"))
    assert "**incomplete** 1/2 (1 failed); random 2/2" in pong
    assert "Incomplete (failed or missing episodes" in text and "Pong. They are not" in text
    assert f"Across {len(atari) - 1} of the 57 Atari-57 games" in text  # all but Pong




def test_a_game_without_a_spec_for_the_protocol_is_skipped_and_said_so(tmp_path, capsys):
    manifest = tmp_path / "bench.yaml"
    manifest.write_text(f"games:\n  Kaboom: {{paper: {HIERARCHIES / 'kaboom-objects.yaml'}}}\n"
                        f"  Pong: {{machado: {HIERARCHIES / 'pong-v5.yaml'}}}\n")
    out = tmp_path / "bench"
    assert main(["bench", "--protocol", "machado", "--manifest", str(manifest), "--out",
                 str(out), "--episodes", "1", "--max-frames", "200", "--backend",
                 "serial", "--no-plot"]) == 0
    printed = capsys.readouterr().out
    assert "skipped under machado: Kaboom (no machado spec in bench.yaml)" in printed
    markdown = (out / "bench.md").read_text(encoding="utf-8")
    assert "Skipped under machado: Kaboom" in markdown
    assert "| random † |" in markdown
    assert "a different protocol from this run's sticky" in markdown
    assert "- Pong: DQN (Machado et al. 2018) ≈15.1" in markdown
    assert not (out / "Kaboom").exists()
    # A damaged bench.json is one line, exit code 2.
    (out / "bench.json").write_text("{", encoding="utf-8")
    capsys.readouterr()
    assert main(["report", str(out)]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith(f"pct report: error: {out / 'bench.json'}: not a usable pct bench "
                          "file (") and "\n" not in err
