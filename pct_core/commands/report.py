"""``pct report DIR...``: our evaluations beside published agents, as a Markdown table."""

from __future__ import annotations

import argparse

from pathlib import Path

from pct_core.bench.run import is_bench_dir, read_table
from pct_core.commands import summary
from pct_core.evaluation.report import load_run, render_report


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "report", help=summary("report"),
        description="Print a Markdown table per game: each results directory's mean, median "
        "and max (from its episodes.csv) beside published agents (random, human, DQN, Rainbow, "
        "Ape-X, IMPALA, R2D2, Agent57, MuZero, the paper's PCT agent), with each figure's "
        "source, protocol and training frames. Approximate figures are marked. A `pct bench` "
        "directory shows its benchmark table.")
    p.add_argument("dirs", nargs="+", metavar="DIR",
                   help="results directories of `pct eval`, or benchmark directories of `pct "
                   "bench` (their table is shown, recomputed from their results directories)")
    p.set_defaults(handler=main)


def main(args: argparse.Namespace) -> int:
    benches = [path for path in args.dirs if is_bench_dir(Path(path))]
    runs = [load_run(path) for path in args.dirs if path not in benches]
    for path in benches:
        print(read_table(Path(path)), end="")
    if runs:
        print(("\n" if benches else "") + render_report(runs), end="")
    return 0
