"""The score histogram (like Figure 3 of Gulrez & Mansell 2021); needs the ``plot`` extra."""

from __future__ import annotations

import io
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from pct_core.evaluation.store import write_atomic

MATPLOTLIB_MISSING = ("matplotlib is not installed, so the score histogram was skipped "
                      "(pip install 'pctagent[plot]' to get it)")


def agg_figure_class() -> Any:
    """matplotlib's ``Figure`` class on the non-interactive Agg backend; None without matplotlib."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        from matplotlib.figure import Figure
    except ImportError:
        return None
    return Figure


def matplotlib_available() -> bool:
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        return False
    return True


def write_histogram(file: Path, scores: Sequence[float], summary: dict[str, Any],
                    title: str, lowest: float | None = None) -> bool:
    """Draw the histogram of ``scores`` into ``file`` (PNG); False when matplotlib is missing.

    ``lowest`` is the game's lowest possible score, where the x axis starts.
    """
    Figure = agg_figure_class()
    if Figure is None:
        return False
    from matplotlib.ticker import MaxNLocator
    figure = Figure(figsize=(7.0, 4.2), dpi=110)
    axes = figure.add_subplot()
    if scores:
        # The whole score range of the game when it is known (0..864 in Breakout, -21..21 in
        # Pong), in at most 48 bins at least one point wide.
        low, high = min(scores), max(scores)
        perfect = summary.get("perfect_score")
        if perfect is not None:
            high = max(high, perfect)
        if lowest is not None:
            low = min(low, lowest)
        span = high - low
        bins = max(1, min(48, int(round(span)))) if span >= 1 else 1
        axes.hist(scores, bins=bins, range=(low, high if high > low else low + 1),
                  color="#4c72b0", edgecolor="white")
        axes.axvline(summary["mean"], color="#c44e52", linewidth=1.5,
                     label=f"mean {summary['mean']:.1f}")
        if summary.get("ci95"):
            axes.axvspan(*summary["ci95"], color="#c44e52", alpha=0.15, label="95% CI of the mean")
        if perfect is not None:
            axes.axvline(perfect, color="#55a868", linestyle="--", linewidth=1,
                         label=f"perfect game {perfect:g}")
        axes.legend(loc="best", fontsize=8, framealpha=0.8)
    axes.yaxis.set_major_locator(MaxNLocator(integer=True))
    axes.set_xlabel("score")
    axes.set_ylabel("episodes")
    axes.set_title(title, fontsize=10)
    figure.tight_layout()
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png")
    write_atomic(file, buffer.getvalue())
    return True
