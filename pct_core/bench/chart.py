"""The bar chart of a benchmark's human-normalised scores (``bench.png``); needs matplotlib."""

from __future__ import annotations

import io
from pathlib import Path
from typing import Any

from pct_core.evaluation.plot import agg_figure_class
from pct_core.evaluation.store import write_atomic

MATPLOTLIB_MISSING = ("matplotlib is not installed, so the bar chart bench.png was skipped "
                      "(pip install 'pctagent[plot]' to get it)")


def write_chart(file: Path, document: dict[str, Any]) -> bool:
    """Draw each complete game's HNS (symlog axis; 0 random, 1 human); False without matplotlib."""
    Figure = agg_figure_class()
    if Figure is None:
        return False
    rows = [r for r in document["games"] if r["hns"] is not None]
    figure = Figure(figsize=(max(5.0, 0.55 * len(rows) + 2), 4.2), dpi=110)
    axes = figure.add_subplot()
    names = [r["game"] + ("" if r["atari57"] else " *") for r in rows]
    values = [r["hns"] for r in rows]
    colours = ["#55a868" if v >= 1 else "#4c72b0" if v >= 0 else "#c44e52" for v in values]
    axes.bar(range(len(rows)), values, color=colours)
    axes.set_xticks(range(len(rows)), names, rotation=45, ha="right", fontsize=8)
    axes.set_yscale("symlog", linthresh=1.0)
    axes.axhline(1.0, color="#55a868", linestyle="--", linewidth=1, label="human (1)")
    axes.axhline(0.0, color="gray", linewidth=0.8, label="random (0)")
    axes.set_ylabel("human-normalised score")
    axes.set_title(f"pct bench, {document['protocol']} protocol, {document['episodes']} "
                   "episode(s) per game", fontsize=10)
    if rows:
        axes.legend(loc="best", fontsize=8)
    figure.tight_layout()
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png")
    write_atomic(file, buffer.getvalue())
    return True
