"""A hierarchy's graph as a picture: PNG or SVG through Graphviz's ``dot``, else matplotlib."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

from pct_core.errors import UsageError
from pct_core.observe.graph import Graph, to_dot
from pct_core.observe.graph_mpl import draw_with_matplotlib
from pct_core.paths import write_output


MATPLOTLIB_MAX_UNITS = 200
"""The most units the matplotlib layout draws (its placement grows with the square of them)."""


def graphviz_available() -> bool:
    return shutil.which("dot") is not None


def render_picture(graph: Graph, out: Path, engine: str = "auto", *, replace: bool = True) -> str:
    """Write a PNG or SVG; returns the engine used (``graphviz`` or ``matplotlib``).
    ``replace=False``: a file another run wrote meanwhile is kept (``write_output``)."""
    if engine == "graphviz" or (engine == "auto" and graphviz_available()):
        if not graphviz_available():
            raise UsageError("--engine graphviz: the 'dot' program is not on the PATH "
                             "(install Graphviz, or use --engine matplotlib)")
        fmt = out.suffix.lower().lstrip(".")
        done = subprocess.run(["dot", f"-T{fmt}", "-Gdpi=110"],
                              input=to_dot(graph).encode("utf-8"), capture_output=True)
        if done.returncode != 0:
            message = " ".join(done.stderr.decode(errors="replace").split())
            raise UsageError(f"dot failed: {message}")
        write_output(out, done.stdout, replace=replace)  # the one checked writer
        return "graphviz"
    units = sum(1 for node in graph.nodes.values() if node.kind == "unit")
    if units > MATPLOTLIB_MAX_UNITS:
        raise UsageError(f"--engine matplotlib lays out at most {MATPLOTLIB_MAX_UNITS} units, and "
                         f"this hierarchy has {units}: install Graphviz (--engine graphviz), or "
                         "write .dot, .md or .mmd")
    draw_with_matplotlib(graph, out, replace=replace)
    return "matplotlib"
