"""Tally stored `benchmarks/reorganise.py` results by walk seed: the counts the docs give.

Each JSON that `benchmarks/reorganise.py --results` writes is one run: one start, one walk
seed. Runs whose file names differ only by ``-walkK`` are one command over walk seeds (walk
seed 0 has no ``-walk0``). For each such command this prints learnt.yaml's score (best.yaml's
in brackets) on the evaluation seeds by walk seed, and how many runs reach issue 28's line:

- from a detuned start (``--start factor``): 90% of the hand-tuned score on the same seeds;
- from any other start (explore's gains, ``--start explore``; candidate inputs, ``--start
  inputs``) and beside a hand-tuned score of 0 or less: the hand-set score itself (on Skiing,
  whose scores are negative, 90% of it would be a higher bar than 100%).

A score is shown as % of the hand-tuned one where that is above 0 (a score of 0 or below then
in points), else as it is. The frames the walks played are the range over the runs.

Usage::

    python benchmarks/reorganise_tally.py [JSON ...]

(default: every ``benchmarks/results/reorganise-*.json``; quote a glob for the shell, or let
the shell expand it: ``'benchmarks/results/reorganise-pong-v5-machado-x*-between-dpdir*.json'``.)
"""

from __future__ import annotations

import argparse
import glob
import json
import re
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "benchmarks" / "results"
LINE = 0.9
"""The share of the hand-tuned score a run from a detuned start must reach (issue 28)."""
WALK = re.compile(r"-walk\d+(?=\.json$)")


@dataclass(frozen=True)
class Run:
    """One stored run: its walk seed, the scores' means, the frames its walk played."""

    walk_seed: int
    start: str
    hand: float
    learnt: float
    best: float | None
    frames: int


def command_name(path: Path) -> str:
    """The file's name without its walk seed: the name every walk seed of one command shares."""
    return WALK.sub("", path.name).removesuffix(".json")


def read_run(path: Path) -> Run:
    """The numbers of one stored run; a file that is not one ends the script in one line."""
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
        best = data.get("best")
        return Run(int(data.get("walk_seed", 0)), str(data.get("start", "factor")),
                   float(data["hand"]["mean"]), float(data["after"]["mean"]),
                   float(best["mean"]) if best else None, int(data["reorganise"]["frames"]))
    except (OSError, ValueError, KeyError, TypeError) as error:
        raise SystemExit(f"{path}: not a benchmarks/reorganise.py result ({error})") from None


def bar(run: Run) -> float:
    """The score the run must reach: 90% of the hand-tuned one from a detuned start (when
    that is above 0), else the hand-set score itself (explore's and the inputs' starts)."""
    if run.start == "factor" and run.hand > 0:
        return LINE * run.hand
    return run.hand


def shown(score: float, hand: float) -> str:
    """A score as the docs' tables give it: % of a hand-tuned score above 0, a score of 0 or
    below then in points; beside a hand-tuned score of 0 or below, the score itself."""
    if hand <= 0:
        return f"{score:.1f}"
    if score <= 0:
        return f"{score:.1f} points"
    return f"{100 * score / hand:.1f}%"


def tally(name: str, runs: list[Run]) -> list[str]:
    """The lines printed for one command: a heading, one line per walk seed, the counts."""
    runs = sorted(runs, key=lambda run: run.walk_seed)
    hand = runs[0].hand
    line = (f"{LINE:.0%} of it" if runs[0].start == "factor" and hand > 0
            else "the hand-set score")
    lines = [f"{name} (hand-tuned {hand:.4g} on the same seeds; the line: {line})"]
    for run in runs:
        best = f" ({shown(run.best, run.hand)})" if run.best is not None else ""
        lines.append(f"  walk seed {run.walk_seed}: {shown(run.learnt, run.hand)}{best}")
    reached = sum(run.learnt >= bar(run) for run in runs)
    with_best = [run for run in runs if run.best is not None]
    counts = f"  learnt.yaml: {reached} of {len(runs)} at the line"
    if with_best:
        counts += (f"; best.yaml: {sum(run.best >= bar(run) for run in with_best)} of "
                   f"{len(with_best)}")
    frames = [run.frames for run in runs]
    lines.append(counts + f"; frames {min(frames):,}-{max(frames):,}")
    hands = {run.hand for run in runs}
    if len(hands) > 1:  # walks of one command share the hand-tuned evaluation
        lines.append(f"  (hand-tuned scores differ between these runs: {sorted(hands)})")
    return lines


def tally_files(paths: Iterable[Path]) -> list[str]:
    """Every command's lines, commands in name order."""
    commands: dict[str, list[Run]] = {}
    for path in paths:
        commands.setdefault(command_name(path), []).append(read_run(path))
    lines: list[str] = []
    for name in sorted(commands):
        lines.extend(tally(name, commands[name]))
    return lines


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("results", nargs="*", metavar="JSON",
                        help="result files or quoted globs (default: every "
                        "benchmarks/results/reorganise-*.json)")
    patterns = parser.parse_args(argv).results or [str(RESULTS / "reorganise-*.json")]
    paths = sorted({Path(p) for pattern in patterns for p in glob.glob(pattern)})
    if not paths:
        raise SystemExit(f"no file matches {' '.join(patterns)}")
    print("\n".join(tally_files(paths)))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
