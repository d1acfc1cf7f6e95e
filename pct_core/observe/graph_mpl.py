"""Drawing a hierarchy graph with matplotlib alone (when Graphviz is not installed).

Layout: one row per level, top level first; units of a level side by side in
the left part; each signal in a column on the right, at the row of the first
unit that perceives it; then the actuator under the units, and the game and
the perception plugin at the bottom, closing the loop.
"""

from __future__ import annotations

import io
from pathlib import Path
from typing import Any

from pct_core.observe.graph import Graph, Node
from pct_core.observe.plot import require_matplotlib
from pct_core.paths import write_output

BOX = {
    "unit": dict(boxstyle="round,pad=0.45", facecolor="#e8f0fe", edgecolor="#3b6fd6"),
    "signal": dict(boxstyle="round4,pad=0.3", facecolor="#fff4d6", edgecolor="#c99a1a"),
    "actuator": dict(boxstyle="square,pad=0.45", facecolor="#e6f6e6", edgecolor="#2f8f2f"),
    "env": dict(boxstyle="sawtooth,pad=0.45", facecolor="#eeeeee", edgecolor="#555555"),
    "perception": dict(boxstyle="square,pad=0.45", facecolor="#fff4d6", edgecolor="#c99a1a"),
}
SWITCH_BOX = dict(boxstyle="roundtooth,pad=0.45", facecolor="#f1e6fa", edgecolor="#8e44ad")
"""A unit written as a switch: not a control unit, so not drawn as one."""
EDGE = {
    "reference": dict(color="#3b6fd6", lw=1.8),
    "drive": dict(color="#2f8f2f", lw=1.8),
    "perception": dict(color="#c99a1a", lw=1.0),
    "action": dict(color="#555555", lw=1.2),
    "frames": dict(color="#555555", lw=1.2),
    "signals": dict(color="#c99a1a", lw=0.9, linestyle="--"),
}
ROW = 1.25
SIGNAL_X = 3.4


PER_ROW = 3
"""Units drawn side by side at most; a level with more is wrapped onto further rows."""


def _level_rows(graph: Graph) -> tuple[dict[int, list[Node]], dict[int, int]]:
    """Units by level, and the first drawing row of each level (wide levels take several)."""
    by_level: dict[int, list[Node]] = {}
    for node in graph.nodes.values():
        if node.kind == "unit":
            by_level.setdefault(node.level, []).append(node)
    first_row: dict[int, int] = {}
    row = 1
    for level in sorted(by_level):
        first_row[level] = row
        row += -(-len(by_level[level]) // PER_ROW)
    return by_level, first_row


def _positions(graph: Graph) -> tuple[dict[str, tuple[float, float]], int]:
    """Each node's centre, and the number of unit rows drawn."""
    pos: dict[str, tuple[float, float]] = {}
    by_level, first_row = _level_rows(graph)
    unit_rows = 0
    for level, nodes in by_level.items():
        for start in range(0, len(nodes), PER_ROW):
            chunk = nodes[start:start + PER_ROW]
            row = first_row[level] + start // PER_ROW
            unit_rows = max(unit_rows, row)
            n = len(chunk)
            for i, node in enumerate(chunk):
                x = 0.0 if n == 1 else -1.6 + 3.2 * i / (n - 1)
                pos[node.id] = (x, -row * ROW)
    bottom = unit_rows
    pos["actuator"] = (0.0, -(bottom + 1) * ROW)
    pos["env"] = (0.0, -(bottom + 2) * ROW)
    pos["perception"] = (SIGNAL_X, -(bottom + 2) * ROW)
    signals: dict[int, list[Node]] = {}
    for node in graph.nodes.values():
        if node.kind == "signal":
            row = first_row.get(node.level, bottom + 1) if node.level else bottom + 1
            signals.setdefault(row, []).append(node)
    for row, nodes in signals.items():
        n = len(nodes)
        for i, node in enumerate(nodes):
            pos[node.id] = (SIGNAL_X, -row * ROW + (0.38 * ((n - 1) / 2 - i)))
    return pos, unit_rows


def draw_with_matplotlib(graph: Graph, out: Path, *, replace: bool = True) -> None:
    """Write the graph as a PNG or SVG picture to ``out``."""
    Figure = require_matplotlib("drawing a PNG or SVG")
    pos, unit_rows = _positions(graph)
    rows = unit_rows + 2
    wide = any(pos[n.id][0] != 0.0 for n in graph.nodes.values() if n.kind == "unit")
    left = -3.2 if wide else -2.2
    fig = Figure(figsize=(10, 1.55 * rows + (1.3 if wide else 0.9)), dpi=110)
    ax = fig.add_axes((0, 0, 1, 1))
    ax.set_xlim(left, 4.6)
    head = 0.55 * ROW if wide else 0.25 * ROW  # room for arrows going round a row
    ax.set_ylim(-(rows + 0.6) * ROW, head)
    ax.axis("off")
    ax.text(left + 0.1, head - 0.13 * ROW, f"PCT hierarchy: {graph.name}", fontsize=12, weight="bold",
            va="top")
    ax.text(left + 0.1, head - 0.13 * ROW - 0.3, "thick arrows: an output sets a reference (or drives "
            "the actuator)  ·  thin: a signal enters an input function  ·  dashed: where the "
            "signals come from", fontsize=7.5, color="#555555", va="top")
    signal_ys = [pos[n.id][1] for n in graph.nodes.values() if n.kind == "signal"]
    if signal_ys:
        from matplotlib.patches import FancyBboxPatch

        top, low = max(signal_ys) + 0.35, min(signal_ys) - 0.35
        ax.add_patch(FancyBboxPatch((SIGNAL_X - 0.62, low), 1.24, top - low,
                                    boxstyle="round,pad=0.05", facecolor="#fffaf0",
                                    edgecolor="#e3c97a", lw=0.8, zorder=1))
        ax.text(SIGNAL_X, top + 0.04, "signals", ha="center", va="bottom", fontsize=8,
                color="#8a6a10")
        bus = (SIGNAL_X, low - 0.06)
    artists: dict[str, Any] = {}
    for node in graph.nodes.values():
        x, y = pos[node.id]
        text = node.title if not node.lines else node.title + "\n" + "\n".join(node.lines)
        size = 8.5 if node.kind == "signal" else 9
        artists[node.id] = ax.text(x, y, text, ha="center", va="center", fontsize=size,
                                   family="DejaVu Sans", bbox=SWITCH_BOX if node.switch else BOX[node.kind], zorder=3,
                                   linespacing=1.35,
                                   weight="normal")
    for edge in graph.edges:
        source, target = artists[edge.source], artists[edge.target]
        (x0, y0), (x1, y1) = pos[edge.source], pos[edge.target]
        style = dict(EDGE[edge.kind])
        lw, colour, ls = style["lw"], style["color"], style.get("linestyle", "-")
        if edge.kind in ("reference", "drive", "action") and abs(x0 - x1) < 1e-6 and y0 > y1:
            a, b, rad = (0.5, 0.0), (0.5, 1.0), 0.0
        elif edge.kind == "frames":
            a, b, rad = (1.0, 0.5), (0.0, 0.5), 0.0
        elif edge.kind == "signals" and edge.source == "perception":
            continue  # one arrow into the signal column, drawn below
        elif edge.kind == "signals":
            a, b, rad = (1.0, 0.5), (0.0, 0.5), -0.2
        elif edge.source.startswith("signal_"):
            a, b = (0.0, 0.5), (1.0, 0.5)
            rad = 0.0 if abs(y0 - y1) < 0.5 else (0.15 if y0 > y1 else -0.15)
            blocked = any(n.kind == "unit" and n.id != edge.target
                          and abs(pos[n.id][1] - y1) < 0.5 and x1 < pos[n.id][0] < x0
                          for n in graph.nodes.values())
            if blocked:  # another unit of the row is in the way: go round, above the row
                a, b, rad = (0.0, 0.5), (0.5, 1.0), 0.22
        else:
            a, b, rad = (0.5, 0.0), (0.5, 1.0), 0.15
        ax.annotate("", xy=b, xycoords=target, xytext=a, textcoords=source,
                    arrowprops=dict(arrowstyle="-|>", color=colour, lw=lw, linestyle=ls,
                                    shrinkA=1, shrinkB=1, mutation_scale=12,
                                    connectionstyle=f"arc3,rad={rad}"), zorder=2)
        if edge.label and edge.kind == "frames":
            ax.text((x0 + x1) / 2, y0 + 0.06, edge.label, fontsize=7.5, color=colour,
                    ha="center", va="bottom", zorder=4)
        elif edge.label and edge.kind in ("reference", "drive", "action"):
            ax.text((x0 + x1) / 2 + 0.08, (y0 + y1) / 2, edge.label, fontsize=7.5,
                    color=colour, ha="left", va="center", zorder=4)
        elif edge.label and edge.kind == "perception":
            ax.text(x1 + 0.3 * (x0 - x1), y1 + 0.3 * (y0 - y1) + 0.06, edge.label,
                    fontsize=7.5, color="#8a6a10", ha="center", va="bottom", zorder=4)
    if signal_ys and any(e.source == "perception" and e.kind == "signals" for e in graph.edges):
        ax.annotate("", xy=bus, xycoords="data", xytext=(0.5, 1.0), textcoords=artists["perception"],
                    arrowprops=dict(arrowstyle="-|>", color=EDGE["signals"]["color"], lw=1.0,
                                    linestyle="--", shrinkA=1, shrinkB=0, mutation_scale=12),
                    zorder=2)
    buffer = io.BytesIO()  # then the one checked writer: links followed, atomic, one line
    fig.savefig(buffer, format=Path(out).suffix.lower().lstrip(".") or "png")
    write_output(out, buffer.getvalue(), replace=replace)
