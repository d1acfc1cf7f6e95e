"""The comparison report: our evaluations beside published agents, as Markdown tables."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from pct_core.evaluation.protocols import PROTOCOLS
from pct_core.evaluation.stats import summarize
from pct_core.evaluation.store import ResultsDir, requested_episodes
from pct_core.games import PublishedScore, published_for

APPROX = "≈"
DIFFERENT = "different protocol"
NOT_A_PROTOCOL = "none"
COLUMNS = ("agent", "protocol", "episodes", "mean", "95% CI of mean", "median", "max",
           "training frames", "source")


@dataclass(frozen=True)
class RunSummary:
    """One results directory, summarized from its episodes.csv."""

    path: str
    spec_name: str
    game: str
    protocol: str
    env_id: str
    env_kwargs: dict[str, Any]
    noop_max: int
    max_frames: int | None
    stats: dict[str, Any]
    agent: str = "hierarchy"
    requested: int | None = None
    """Episodes the last evaluation asked for (None: not known)."""


def load_run(path: str) -> RunSummary:
    results = ResultsDir.read(path)
    m = results.manifest
    game = m.get("game") or m.get("env_id", "?")
    return RunSummary(path=str(path), spec_name=m.get("spec_name", "?"), game=game,
                      protocol=m.get("protocol", "?"), env_id=m.get("env_id", "?"),
                      env_kwargs=m.get("env_kwargs") or {}, noop_max=m.get("noop_max", 0),
                      max_frames=m.get("max_frames"),
                      stats=summarize(list(results.latest().values()), game),
                      agent=m.get("agent", "hierarchy"),
                      requested=requested_episodes(Path(path)))


def _number(value: float | None, approx: bool = False) -> str:
    """A figure as written: ``21`` stays ``21``, ``21.0`` stays ``21.0``, ``129.07`` is ``129.1``."""
    if value is None:
        return "-"
    text = str(value) if isinstance(value, int) else f"{value:.1f}"
    return APPROX + text if approx else text


def _score(value: float | None) -> str:
    return "-" if value is None else f"{value:g}"


def _cell(text: str) -> str:
    return text.replace("|", "\\|")


def _run_protocol(run: RunSummary) -> str:
    k = run.env_kwargs
    parts = [run.env_id]
    if "frameskip" in k:
        parts.append(f"frameskip {k['frameskip']}")
    if "repeat_action_probability" in k:
        parts.append(f"sticky {k['repeat_action_probability']:g}")
    if k.get("full_action_space"):
        parts.append("18 actions")
    parts.append(f"no-ops 0-{run.noop_max}" if run.noop_max else "no no-ops")
    if run.max_frames:
        parts.append(f"stopped at {run.max_frames} frames")
    return f"{run.protocol}: " + ", ".join(parts)


def _run_row(run: RunSummary) -> list[str]:
    s = run.stats
    notes = []
    if not s["n"]:
        notes.append("empty: no finished episode")
    elif run.requested and s["n"] < run.requested:
        notes.append(f"incomplete: {s['n']} of {run.requested} finished")
    if s["errors"]:
        notes.append(f"{s['errors']} failed")
    if s.get("frozen"):
        notes.append(f"{s['frozen']} frozen, scored at the freeze")
    episodes = str(s["n"]) + (f" ({', '.join(notes)})" if notes else "")
    ci = f"[{s['ci95'][0]:.1f}, {s['ci95'][1]:.1f}]" if s["ci95"] else "-"
    mean = "-" if s["mean"] is None else f"{s['mean']:.1f}"
    name = run.spec_name if run.agent == "hierarchy" else f"{run.agent} agent"
    return [f"**{name}** (this run)", _run_protocol(run), episodes, mean,
            ci, _score(s["median"]), _score(s["max"]), "0", f"`{run.path}`"]


def _published_row(p: PublishedScore, notes: list[str], same: bool) -> list[str]:
    source = f"[{p.source.split(',')[0]}]({p.url})" if p.url else p.source.split(",")[0]
    name = p.agent
    if p.note:
        notes.append(f"{p.agent}, {p.game}: {p.note}.")
        name += f" [{len(notes)}]"
    frames = APPROX + p.training_frames if p.training_frames_approx else p.training_frames
    protocol = p.protocol if same or p.protocol_id == NOT_A_PROTOCOL else (
        f"{DIFFERENT}: {p.protocol}")
    if p.mean_range is not None:
        low, high = p.mean_range
        mean = (APPROX if "mean" in p.approx else "") + f"{_number(low)}-{_number(high)}"
    else:
        mean = _number(p.mean, "mean" in p.approx)
    return [name, protocol, "-", mean, "-", _number(p.median, "median" in p.approx),
            _number(p.max, "max" in p.approx), frames, source]


def _table(rows: Sequence[Sequence[str]]) -> list[str]:
    lines = ["| " + " | ".join(COLUMNS) + " |", "|" + "---|" * len(COLUMNS)]
    lines += ["| " + " | ".join(_cell(c) for c in row) + " |" for row in rows]
    return lines


def comparable_ids(protocol: str) -> tuple[str, ...]:
    """The published ``protocol_id`` values measured like our ``protocol`` (none if unknown)."""
    known = PROTOCOLS.get(protocol)
    return known.published_as if known is not None else ()


def ordered_published(game: str, protocol: str) -> list[tuple[PublishedScore, bool]]:
    """The published rows of ``game`` beside a ``protocol`` run: (row, same protocol), same first."""
    ids = comparable_ids(protocol)
    published = published_for(game)
    return ([(p, True) for p in published if p.protocol_id in ids]
            + [(p, False) for p in published if p.protocol_id not in ids])


def render_report(runs: Sequence[RunSummary]) -> str:
    """Markdown: per game and protocol, our runs, then the published agents of that protocol,
    then the others, labelled "different protocol"."""
    games = list(dict.fromkeys(run.game for run in runs))
    lines = ["# PCT agents beside published agents", ""]
    any_approx = any_capped = any_different = any_frozen = False
    for game in games:
        lines += [f"## {game}", ""]
        protocols = list(dict.fromkeys(run.protocol for run in runs if run.game == game))
        for protocol in protocols:
            notes: list[str] = []
            ours = [run for run in runs if run.game == game and run.protocol == protocol]
            published = ordered_published(game, protocol)
            rows = [_run_row(run) for run in ours]
            rows += [_published_row(p, notes, same) for p, same in published]
            any_approx |= any(p.approx or p.training_frames_approx for p, _ in published)
            any_capped |= any(run.max_frames for run in ours)
            any_frozen |= any(run.stats.get("frozen") for run in ours)
            any_different |= any(not same for _, same in published)
            lines += [f"### {game}, {protocol} protocol", "", *_table(rows), ""]
            if not published:
                lines += [f"No published figures for {game} in pct_core/data/published.yaml.", ""]
            elif not any(same for _, same in published):
                lines += [f"No published figure for {game} was measured under the {protocol} "
                          "protocol: every row is a different protocol.", ""]
            lines += [f"[{i}] {note}" for i, note in enumerate(notes, start=1)]
            if notes:
                lines.append("")
    lines.append("Scores are raw game scores; our runs need 0 training frames. "
                 "Published figures are means over evaluation episodes unless noted; "
                 "`max` is the best single episode.")
    if any_different:
        lines.append(f"Rows marked \"{DIFFERENT}\" were measured under another protocol than "
                     "the runs of their table (e.g. no-op starts without sticky actions, at "
                     "frameskip 4): they are shown for reference, not like for like.")
    if any_approx:
        lines.append(f"{APPROX} marks a figure as commonly tabulated or read from a source's "
                     "data files, not checked against the paper's own table: check the source "
                     "before quoting it.")
    if any_frozen:
        lines.append("A frozen episode is one where the emulator stopped playing the game (ale-py "
                     "0.12: Pong at frame 65,210, Breakout at 65,536); it ends there and is "
                     "scored as the screen showed it (docs/protocols.md).")
    if any_capped:
        lines.append("A run stopped at a frame limit is not a full-length evaluation.")
    if any(run.requested and run.stats["n"] < run.requested or not run.stats["n"] for run in runs):
        lines.append("An incomplete or empty run's figures are over the episodes finished so far "
                     "(a run stopped or failed before the end): run its `pct eval` command "
                     "again to resume it.")
    lines.append("Sources and protocols: pct_core/data/published.yaml and docs/protocols.md.")
    return "\n".join(lines) + "\n"
