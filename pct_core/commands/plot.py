"""``pct plot trace.csv --out signals.png``: reference and perception of every level over time."""

from __future__ import annotations

import argparse

from pct_core.commands import summary
from pct_core.commands.options import positive_int, short_text
from pct_core.observe.plot import (
    INSTALL_HINT,
    PLOT_EXTENSIONS,
    plot_trace,
    require_matplotlib,
)
from pct_core.observe.trace import read_trace
from pct_core.paths import check_output_file


MAX_TITLE = 300
"""The longest --title: a few lines across a figure; more is not readable, only slow to draw."""


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("plot", help=summary("plot"),
                       description="Draw a trace written by 'pct trace': one panel per level "
                       "with each unit's reference (dashed) and perception over the agent steps, "
                       "life losses as red lines and rewards as triangles, and a last panel with "
                       f"the score and lives. Needs matplotlib ({INSTALL_HINT}).")
    p.add_argument("trace", metavar="TRACE", help="a CSV file written by 'pct trace'")
    p.add_argument("--out", required=True, metavar="FILE",
                   help=f"the picture to write ({', '.join(PLOT_EXTENSIONS)})")
    p.add_argument("--start", type=positive_int, metavar="STEP", help="first step to draw")
    p.add_argument("--end", type=positive_int, metavar="STEP", help="last step to draw")
    p.add_argument("--title", type=short_text(MAX_TITLE),
                   help=f"title of the figure, at most {MAX_TITLE} characters (default: the "
                   "trace's file name)")
    p.add_argument("--force", action="store_true",
                   help="replace the --out file if it exists (without it, an existing file is kept)")
    p.set_defaults(handler=main)


def main(args: argparse.Namespace) -> int:
    out = check_output_file(args.out, PLOT_EXTENSIONS, replace=args.force)
    require_matplotlib()
    trace = read_trace(args.trace)
    rows = plot_trace(trace, out, start=args.start, end=args.end, title=args.title,
                      replace=args.force)
    levels = len(trace.levels)
    print(f"{args.trace}: {rows} steps, {levels} level(s) -> {out}")
    return 0
