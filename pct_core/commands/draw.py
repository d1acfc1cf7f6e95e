"""``pct draw SPEC --out tree.png|.svg|.dot|.md|.mmd``: the hierarchy as a picture or as text."""

from __future__ import annotations

import argparse

from pct_core.binding.check import load_checked_spec
from pct_core.commands import summary
from pct_core.errors import UsageError
from pct_core.observe.graph import (
    DRAW_EXTENSIONS,
    hierarchy_graph,
    to_dot,
    to_markdown,
    to_mermaid,
)
from pct_core.observe.graph_picture import render_picture
from pct_core.paths import OutputError, check_output_file, write_output


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("draw", help=summary("draw"),
                       description="Draw the hierarchy of a spec: every unit with its level, "
                       "gain, input and output function; which unit's output sets which "
                       "reference; the signals each unit perceives; the actuator and the loop "
                       "through the game. The extension of --out picks the format: .dot/.gv "
                       "(Graphviz), .md (Markdown with a Mermaid chart), .mmd (Mermaid), "
                       ".png/.svg (Graphviz's dot if installed, else matplotlib).")
    p.add_argument("spec", metavar="SPEC", help="hierarchy YAML file")
    p.add_argument("--out", required=True, metavar="FILE",
                   help=f"the file to write ({', '.join(DRAW_EXTENSIONS)})")
    p.add_argument("--engine", choices=("auto", "graphviz", "matplotlib"), default="auto",
                   help="how .png/.svg are drawn (default: graphviz when 'dot' is installed)")
    p.add_argument("--force", action="store_true",
                   help="replace the --out file if it exists (without it, an existing file is kept)")
    p.set_defaults(handler=main)


def main(args: argparse.Namespace) -> int:
    out = check_output_file(args.out, DRAW_EXTENSIONS, replace=args.force)
    checked = load_checked_spec(args.spec)
    graph = hierarchy_graph(checked)
    suffix = out.suffix.lower()
    how = suffix.lstrip(".")
    try:
        if suffix in (".dot", ".gv"):
            write_output(out, to_dot(graph), replace=args.force)
        elif suffix == ".mmd":
            write_output(out, to_mermaid(graph), replace=args.force)
        elif suffix == ".md":
            write_output(out, to_markdown(graph, args.spec), replace=args.force)
        else:
            how = f"{how} via {render_picture(graph, out, args.engine, replace=args.force)}"
    except OutputError:  # e.g. another run wrote it meanwhile: as every command says it
        raise
    except OSError as exc:
        raise UsageError(f"--out {args.out}: cannot write: {exc.strerror}") from None
    units = sum(1 for n in graph.nodes.values() if n.kind == "unit")
    print(f"{checked.spec.name}: {units} units in {graph.max_level} levels -> {out} ({how})")
    return 0
