"""The tuning curve: best score so far against episodes spent; needs the ``plot`` extra."""

from __future__ import annotations

import io
from collections.abc import Mapping, Sequence
from pathlib import Path

from pct_core.evaluation.plot import agg_figure_class
from pct_core.evaluation.store import write_atomic

MATPLOTLIB_MISSING = ("matplotlib is not installed, so the tuning curve was skipped "
                      "(pip install 'pctagent[plot]' to get it)")

Curve = tuple[Sequence[float], Sequence[float]]


def write_curves(file: Path, curves: Mapping[str, Curve], title: str,
                 lines: Mapping[str, float] | None = None) -> bool:
    """Draw each ``label -> (episodes spent, best score)`` as a step line; False without matplotlib.

    ``lines`` are horizontal reference levels (e.g. the hand-tuned mean), by label.
    """
    Figure = agg_figure_class()
    if Figure is None:
        return False
    figure = Figure(figsize=(7.0, 4.2), dpi=110)
    axes = figure.add_subplot()
    for label, (spent, best) in curves.items():
        axes.step(list(spent), list(best), where="post", label=label, linewidth=1.8)
    for label, level in (lines or {}).items():
        axes.axhline(level, linestyle="--", linewidth=1.0, color="grey")
        axes.annotate(label, (0, level), xytext=(4, 3), textcoords="offset points",
                      fontsize=8, color="dimgrey")
    axes.set_xlabel("episodes spent")
    axes.set_ylabel("best mean score so far")
    axes.set_title(title, fontsize=10)
    axes.grid(True, alpha=0.3)
    if len(curves) > 1 or lines:
        axes.legend(fontsize=8, loc="lower right")
    figure.tight_layout()
    buffer = io.BytesIO()
    figure.savefig(buffer, format=file.suffix.lstrip(".") or "png")
    write_atomic(file, buffer.getvalue())
    return True
