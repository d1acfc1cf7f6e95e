"""``benchmarks/reorganise_tally.py``: the counts of issue 28's tables, from the stored runs.

- the stored machado runs of the docs' measure give the counts docs/results.md states (10 and
  5 of 10 on Breakout, 7 and 8 of 10 on Pong; with `over_limit`, best.yaml 9 and 9, 7 and 9;
  the walk during play: Breakout 2 of 5 from each start, Pong 7 and 8 of 10), and the paper
  protocol's (6 of 12; from explore's gains 0 of 6), so those figures are tied to their JSONs;
- the line is 90% of a hand-tuned score above 0 from a detuned start, the hand-set score
  itself from explore's gains or beside a hand-tuned score of 0 or less (Skiing), and a run
  exactly at it counts;
- scores are shown as the tables show them (%, points, or as they are);
- a file that is not a result, or a pattern that matches nothing, ends it in one line.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from support import ROOT, load_script


TALLY = load_script(ROOT / "benchmarks" / "reorganise_tally.py", "_reorganise_tally")
STORED = ROOT / "benchmarks" / "results"


def _stored(pattern: str) -> list[Path]:
    paths = sorted(STORED.glob(pattern))
    assert paths, pattern
    return paths


def _counts(lines: list[str]) -> dict[str, str]:
    """Each command's name -> its counts line."""
    counts, name = {}, None
    for line in lines:
        if not line.startswith(" "):
            name = line.split(" (", 1)[0]
        elif line.lstrip().startswith("learnt.yaml:"):
            counts[name] = line.strip()
    return counts


def _assert_counts(pattern: str, expected: tuple[tuple[str, int, int, int, int], ...]) -> None:
    """The stored runs of ``pattern``: for each command ``name``, ``learnt`` of ``runs`` at the
    line and ``best`` of the ``kept`` runs that kept a best.yaml."""
    counts = _counts(TALLY.tally_files(_stored(pattern)))
    for name, learnt, runs, best, kept in expected:
        assert counts[f"reorganise-{name}"].startswith(
            f"learnt.yaml: {learnt} of {runs} at the line; best.yaml: {best} of {kept}"), name


def test_the_stored_machado_runs_give_the_counts_the_docs_state():
    lines = TALLY.tally_files(_stored("reorganise-*-v5-machado-x*-between-dpdir*.json"))
    counts = _counts(lines)
    prefix = "reorganise-{}-machado-x{}-between-dpdir"
    assert counts[prefix.format("breakout-v5", "0.3")].startswith(
        "learnt.yaml: 10 of 10 at the line; best.yaml: 10 of 10")
    assert counts[prefix.format("breakout-v5", "3")].startswith(
        "learnt.yaml: 5 of 10 at the line; best.yaml: 6 of 10")
    assert counts[prefix.format("pong-v5", "0.3")].startswith("learnt.yaml: 7 of 10 at the line")
    assert counts[prefix.format("pong-v5", "3")].startswith("learnt.yaml: 8 of 10 at the line")
    # with the drive beyond a limit (over_limit): best.yaml 34 of 40, learnt.yaml 29
    with_terms = prefix + "-dz"
    for game, factor, learnt, best in (("breakout-v5", "0.3", 7, 9), ("breakout-v5", "3", 6, 9),
                                       ("pong-v5", "0.3", 7, 7), ("pong-v5", "3", 9, 9)):
        assert counts[with_terms.format(game, factor)].startswith(
            f"learnt.yaml: {learnt} of 10 at the line; best.yaml: {best} of 10"), (game, factor)
    # every walk seed once, in order, beside the hand-tuned score
    heading = prefix.format("breakout-v5", "3") + " "
    start = next(i for i, line in enumerate(lines) if line.startswith(heading))
    breakout = lines[start:start + 12]
    assert "(hand-tuned 713.4 on the same seeds; the line: 90% of it)" in breakout[0]
    assert [line.split(":")[0].strip() for line in breakout[1:11]] == [
        f"walk seed {k}" for k in range(10)]
    assert breakout[5] == "  walk seed 4: 62.5% (73.4%)"


def test_the_stored_machado_play_walks_give_the_counts_the_docs_state():
    """During play: Breakout 2 of 5 from each start, Pong 7 and 8 of 10 (best.yaml 20 of 20)."""
    _assert_counts("reorganise-*-v5-machado-x*-revert2b*.json",
                   (("breakout-v5-machado-x0.3-revert2b5", 2, 5, 2, 5),
                    ("breakout-v5-machado-x3-revert2b5", 2, 5, 2, 5),
                    ("pong-v5-machado-x0.3-revert2b4.5", 7, 10, 10, 10),
                    ("pong-v5-machado-x3-revert2b4.5", 8, 10, 10, 10)))


def test_the_stored_paper_protocol_runs_give_the_counts_the_docs_state():
    """The paper protocol's gated walk during play, walk seeds 0-2: learnt.yaml 6 of 12 at 90%
    (best.yaml 4 of the 7 runs that kept one); from explore's gains 0 of 6 (best.yaml 2)."""
    _assert_counts("reorganise-*-paper-gated-x*.json",
                   (("breakout-paper-gated-x0.3", 2, 3, 0, 1),
                    ("breakout-paper-gated-x3", 1, 3, 2, 2),
                    ("pong-paper-gated-x0.3", 2, 3, 1, 2),
                    ("pong-paper-gated-x3", 1, 3, 1, 2)))
    _assert_counts("reorganise-*-paper-explore-gated*.json",
                   (("breakout-paper-explore-gated", 0, 3, 2, 3),
                    ("pong-paper-explore-gated", 0, 3, 0, 3)))


def _result(tmp_path: Path, name: str, *, start: str, hand: float, learnt: float,
            best: float | None = None, walk_seed: int = 0, frames: int = 1000) -> Path:
    data = {"start": start, "walk_seed": walk_seed, "hand": {"mean": hand},
            "after": {"mean": learnt}, "reorganise": {"frames": frames}}
    if best is not None:
        data["best"] = {"mean": best}
    path = tmp_path / name
    path.write_text(json.dumps(data), encoding="utf-8")
    return path


def test_the_line_is_90_percent_from_a_detuned_start_and_the_hand_set_score_otherwise(
        tmp_path):
    paths = [
        # a detuned start: 90% of 20 is 18, exactly at it counts; 0 points is shown as points
        _result(tmp_path, "reorganise-g-x3.json", start="factor", hand=20.0, learnt=18.0,
                best=17.9, frames=500),
        _result(tmp_path, "reorganise-g-x3-walk1.json", start="factor", hand=20.0, learnt=0.0,
                best=19.0, walk_seed=1, frames=700),
        # explore's start: the hand-set score itself, 90% of it is not enough
        _result(tmp_path, "reorganise-h-explore.json", start="explore", hand=100.0,
                learnt=95.0),
        _result(tmp_path, "reorganise-h-explore-walk2.json", start="explore", hand=100.0,
                learnt=100.0, walk_seed=2),
        # a negative hand-set score (Skiing): at or above it, shown as it is
        _result(tmp_path, "reorganise-s-x0.3.json", start="factor", hand=-4065.0,
                learnt=-4014.8),
    ]
    lines = TALLY.tally_files(paths)
    assert lines == [
        "reorganise-g-x3 (hand-tuned 20 on the same seeds; the line: 90% of it)",
        "  walk seed 0: 90.0% (89.5%)",
        "  walk seed 1: 0.0 points (95.0%)",
        "  learnt.yaml: 1 of 2 at the line; best.yaml: 1 of 2; frames 500-700",
        "reorganise-h-explore (hand-tuned 100 on the same seeds; the line: the hand-set score)",
        "  walk seed 0: 95.0%",
        "  walk seed 2: 100.0%",
        "  learnt.yaml: 1 of 2 at the line; frames 1,000-1,000",
        "reorganise-s-x0.3 (hand-tuned -4065 on the same seeds; the line: the hand-set score)",
        "  walk seed 0: -4014.8",
        "  learnt.yaml: 1 of 1 at the line; frames 1,000-1,000",
    ]


def test_a_file_that_is_not_a_result_ends_it_in_one_line(tmp_path, capsys):
    bad = tmp_path / "reorganise-bad.json"
    bad.write_text('{"hand": {}}', encoding="utf-8")
    with pytest.raises(SystemExit, match=r"reorganise-bad\.json: not a benchmarks/reorganise"
                       r"\.py result \('mean'\)"):
        TALLY.main([str(bad)])
    with pytest.raises(SystemExit, match="no file matches"):
        TALLY.main([str(tmp_path / "nothing-*.json")])
    assert TALLY.main([str(_result(tmp_path, "reorganise-ok.json", start="factor", hand=1.0,
                                   learnt=1.0))]) == 0
    assert "learnt.yaml: 1 of 1 at the line" in capsys.readouterr().out
