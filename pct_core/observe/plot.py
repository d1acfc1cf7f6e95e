"""Signal plots of a trace: one panel per level (reference and perception), plus score and lives.

Needs matplotlib (the ``plot`` extra); :func:`require_matplotlib` turns its
absence into a one-line error naming the install command.
"""

from __future__ import annotations

import io
from pathlib import Path
from typing import Any

import numpy as np

from pct_core.errors import UsageError
from pct_core.observe.reorganising import reorganisation_columns
from pct_core.observe.trace import Trace
from pct_core.paths import write_output

PLOT_EXTENSIONS = (".png", ".svg", ".pdf")
INSTALL_HINT = "pip install 'pctagent[plot]'"
UNIT_COLOURS = ("#1f77b4", "#9467bd", "#2ca02c", "#8c564b", "#17becf", "#7f7f7f")
REFERENCE_COLOUR = "#ff7f0e"
LIFE_COLOUR = "#d62728"
REWARD_COLOUR = "#2ca02c"
PENALTY_COLOUR = "#d62728"


def require_matplotlib(purpose: str = "plotting") -> Any:
    """The matplotlib ``Figure`` class, or a :class:`UsageError` naming the install command."""
    try:
        from matplotlib.figure import Figure
    except ImportError:
        raise UsageError(f"{purpose} needs matplotlib, which is not installed: "
                         f"{INSTALL_HINT}") from None
    return Figure


def life_loss_steps(trace: Trace) -> np.ndarray:
    """Steps at which ``lives`` went down."""
    lives = trace.columns["lives"]
    if len(lives) < 2:
        return np.array([])
    return trace.steps[1:][np.diff(lives) < 0]


def select(trace: Trace, start: int | None, end: int | None) -> np.ndarray:
    """A boolean mask of the rows with ``start <= step <= end``."""
    steps = trace.steps
    mask = np.ones(len(steps), dtype=bool)
    if start is not None:
        mask &= steps >= start
    if end is not None:
        mask &= steps <= end
    return mask


def plot_trace(trace: Trace, out: Path, *, start: int | None = None, end: int | None = None,
               title: str | None = None, dpi: int = 110, replace: bool = True) -> int:
    """Draw ``trace`` into ``out`` (PNG, SVG or PDF by extension); returns the rows drawn.
    ``replace=False``: a file another run wrote meanwhile is kept (``write_output``)."""
    Figure = require_matplotlib()
    mask = select(trace, start, end)
    rows = int(mask.sum())
    if rows == 0:
        raise UsageError(f"{trace.path}: no steps in the range "
                         f"{start if start is not None else 1}..{end if end is not None else 'end'}"
                         f" (the trace has steps {int(trace.steps[0])}..{int(trace.steps[-1])})")
    steps = trace.steps[mask]
    levels = trace.levels
    measures, parameters = reorganisation_columns(trace.columns)
    extra = 2 if measures or parameters else 0
    """Two panels for a reorganising trace: the walks' measures, the parameters."""
    n_panels = len(levels) + extra + 1
    fig = Figure(figsize=(12, 2.1 * (len(levels) + extra) + 1.9), dpi=dpi,
                 layout="constrained")
    axes = fig.subplots(n_panels, 1, sharex=True,
                        gridspec_kw={"height_ratios": [1.0] * (len(levels) + extra) + [0.8]})
    lost = life_loss_steps(trace)
    lost = lost[(lost >= steps[0]) & (lost <= steps[-1])]
    rewards = trace.columns["reward"][mask]
    gained, penalised = steps[rewards > 0], steps[rewards < 0]
    for ax, (level, units) in zip(axes, levels.items()):
        for k, unit in enumerate(units):
            colour = UNIT_COLOURS[k % len(UNIT_COLOURS)]
            ref_colour = REFERENCE_COLOUR if len(units) == 1 else colour
            ax.plot(steps, trace.unit(level, unit, "reference")[mask], color=ref_colour,
                    linestyle="--", linewidth=1.0, label=f"{unit} reference")
            ax.plot(steps, trace.unit(level, unit, "perception")[mask], color=colour,
                    linewidth=1.0, label=f"{unit} perception")
        ax.set_ylabel(f"L{level}")
        ax.set_title(f"level {level}: {', '.join(units)}", loc="left", fontsize=9)
        _mark_events(ax, lost, gained, penalised)
        ax.legend(loc="lower right", bbox_to_anchor=(1.0, 1.0), fontsize=7,
                  ncols=2 * len(units), frameon=False, borderaxespad=0.1)
        ax.grid(alpha=0.25)
    if extra:
        _plot_reorganisation(axes[len(levels)], axes[len(levels) + 1], steps, mask, measures,
                             parameters)
    events = axes[-1]
    score = trace.columns["score"][mask] if "score" in trace.columns else np.cumsum(rewards)
    events.step(steps, score, where="post", color="black", linewidth=1.0, label="score")
    events.set_ylabel("score")
    if len(gained):
        events.scatter(gained, np.interp(gained, steps, score), marker="^", s=14,
                       color=REWARD_COLOUR, label="reward", zorder=3)
    if len(penalised):
        events.scatter(penalised, np.interp(penalised, steps, score), marker="v", s=14,
                       color=PENALTY_COLOUR, label="negative reward", zorder=3)
    lives = trace.columns["lives"][mask]
    more: tuple[list[Any], list[str]] = ([], [])
    if np.nanmax(trace.columns["lives"]) > 0:  # games without lives (Pong) report 0
        lives_ax = events.twinx()
        lives_ax.step(steps, lives, where="post", color=LIFE_COLOUR, linewidth=1.0, alpha=0.7,
                      label="lives")
        lives_ax.set_ylabel("lives", color=LIFE_COLOUR)
        lives_ax.set_ylim(-0.3, max(1.0, float(np.nanmax(lives))) + 0.5)
        lives_ax.yaxis.get_major_locator().set_params(integer=True)
        more = lives_ax.get_legend_handles_labels()
    for x in lost:
        events.axvline(x, color=LIFE_COLOUR, linewidth=0.8, alpha=0.6)
    handles = events.get_legend_handles_labels()
    events.legend(handles[0] + more[0], handles[1] + more[1], loc="upper left", fontsize=7,
                  ncols=4, framealpha=0.8)
    events.set_xlabel("agent step")
    events.grid(alpha=0.25)
    events.set_xlim(steps[0], steps[-1] if steps[-1] > steps[0] else steps[0] + 1)
    fig.suptitle(title or f"{Path(trace.path).name}: reference and perception per level "
                 f"(red lines: life lost; triangles: rewards)", fontsize=10)
    buffer = io.BytesIO()  # then the one checked writer: links followed, atomic, one line
    try:
        fig.savefig(buffer, format=Path(out).suffix.lower().lstrip(".") or "png")
    except ValueError as exc:  # matplotlib's mathtext parser: a title with a stray `$`
        if title is None:
            raise
        reason = " ".join(str(exc).split())[:120]
        raise UsageError(f"--title {title!r:.80}: matplotlib cannot draw it as math text "
                         f"({reason}); write a literal $ as \\$") from None
    write_output(out, buffer.getvalue(), replace=replace)
    return rows


def _plot_reorganisation(measure_ax: Any, parameter_ax: Any, steps: np.ndarray,
                         mask: np.ndarray, measures: dict[str, np.ndarray],
                         parameters: dict[str, np.ndarray]) -> None:
    """The walks' running measures of their intrinsic error, and the reorganised parameters
    (on a log scale when they are all positive: gains and limits move by factors)."""
    for k, (group, values) in enumerate(measures.items()):
        measure_ax.plot(steps, values[mask], color=UNIT_COLOURS[k % len(UNIT_COLOURS)],
                        linewidth=1.0, label=f"{group} measure")
    measure_ax.set_ylabel("intrinsic error")
    measure_ax.set_title("reorganisation: each walk's running measure of its error", loc="left",
                         fontsize=9)
    positive = True
    for k, (name, values) in enumerate(parameters.items()):
        shown = values[mask]
        positive = positive and bool(np.all(shown > 0))
        parameter_ax.plot(steps, shown, color=UNIT_COLOURS[k % len(UNIT_COLOURS)],
                          linewidth=1.0, label=name)
    if positive and parameters:
        parameter_ax.set_yscale("log")
    parameter_ax.set_ylabel("parameters")
    parameter_ax.set_title("reorganisation: the parameters", loc="left", fontsize=9)
    for ax in (measure_ax, parameter_ax):
        if ax.get_legend_handles_labels()[0]:
            ax.legend(loc="lower right", bbox_to_anchor=(1.0, 1.0), fontsize=7,
                      ncols=max(1, len(parameters)), frameon=False, borderaxespad=0.1)
        ax.grid(alpha=0.25)


def _mark_events(ax: Any, lost: np.ndarray, gained: np.ndarray, penalised: np.ndarray) -> None:
    for x in lost:
        ax.axvline(x, color=LIFE_COLOUR, linewidth=0.8, alpha=0.6)
    top = ax.get_xaxis_transform()
    if len(gained):
        ax.scatter(gained, np.full(len(gained), 0.97), transform=top, marker="v", s=10,
                   color=REWARD_COLOUR, zorder=3, clip_on=False)
    if len(penalised):
        ax.scatter(penalised, np.full(len(penalised), 0.97), transform=top, marker="v", s=10,
                   color=PENALTY_COLOUR, zorder=3, clip_on=False)
