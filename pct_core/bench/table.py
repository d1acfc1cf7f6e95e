"""The benchmark table: per game our score, the measured random agent, the published agents,
human-normalised scores and marks; across the Atari-57 games the aggregates.

The table is computed from the results directories alone (``DIR/<Game>`` and
``DIR/<Game>-random``, ordinary ``pct eval`` directories) and the list of
games in ``DIR/bench.json``, so ``pct report DIR`` shows the same table as
``pct bench`` wrote.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from pct_core.bench.aggregate import METHOD, aggregate, human_normalised
from pct_core.evaluation.stats import summarize
from pct_core.evaluation.store import MANIFEST, ResultsDir
from pct_core.games import atari57_games, published_figure, published_for

RANDOM_AGENT = "random"
HUMAN_AGENT = "human (Rainbow / Agent57 tables)"
"""The published rows human-normalised scores are computed from (as dqn_zoo's atari_data.py)."""
PUBLISHED_COLUMNS = {"random": RANDOM_AGENT, "human": HUMAN_AGENT, "DQN": "DQN (Nature)",
                     "Agent57": "Agent57", "MuZero": "MuZero"}
"""Table column -> the published agent it shows (all measured with no-op starts)."""
STICKY = "sticky_actions"

COMPLETE, INCOMPLETE, SKIPPED = "complete", "incomplete", "skipped"


@dataclass
class Measured:
    """One results directory's episodes 0..N-1, summarized."""

    path: str
    spec_name: str
    wanted: int
    n: int
    errors: int
    mean: float | None
    ci95: list[float] | None
    scores: list[float]

    @property
    def complete(self) -> bool:
        return self.n == self.wanted and not self.errors


def measure(path: Path, episodes: int) -> Measured:
    """Episodes 0..episodes-1 of the results directory ``path`` (none if it does not exist)."""
    if not (path / MANIFEST).exists():
        return Measured(str(path), "?", episodes, 0, 0, None, None, [])
    results = ResultsDir.read(path)
    rows = [row for index, row in results.latest().items() if index < episodes]
    stats = summarize(rows, results.manifest.get("game", "?"))
    return Measured(str(path), results.manifest.get("spec_name", "?"), episodes, stats["n"],
                    stats["errors"], stats["mean"], stats["ci95"],
                    [r.score for r in sorted(rows, key=lambda r: r.episode) if r.ok])


@dataclass
class GameRow:
    game: str
    status: str
    """complete, incomplete (failed or missing episodes: not aggregated) or skipped."""
    spec: str | None
    atari57: bool
    ours: Measured | None = None
    random_here: Measured | None = None
    published: dict[str, float | None] = field(default_factory=dict)
    published_approx: dict[str, bool] = field(default_factory=dict)
    sticky: list[dict[str, Any]] = field(default_factory=list)
    """Published sticky-action figures of the game: agent, mean, approx."""
    hns: float | None = None
    hns_measured_random: float | None = None
    ge_human: bool | None = None
    gt_agent57: bool | None = None
    above_random_here: bool | None = None
    """Clearly above the random agent measured here: the two 95% CIs do not overlap."""
    note: str = ""


def _published(game: str) -> tuple[dict[str, float | None], dict[str, bool], list[dict[str, Any]]]:
    values, approx = {}, {}
    for column, agent in PUBLISHED_COLUMNS.items():
        figure = published_figure(game, agent)
        values[column] = figure.mean if figure is not None else None
        approx[column] = bool(figure is not None and "mean" in figure.approx)
    sticky = [{"agent": p.agent, "mean": p.mean,
               "mean_range": list(p.mean_range) if p.mean_range else None,
               "approx": "mean" in p.approx}
              for p in published_for(game) if p.protocol_id == STICKY]
    return values, approx, sticky


def game_row(game: str, spec: str | None, directory: Path, episodes: int, with_random: bool,
             note: str = "") -> GameRow:
    """One game's row from ``directory/<game>`` and ``directory/<game>-random``."""
    values, approx, sticky = _published(game)
    row = GameRow(game, SKIPPED if spec is None else COMPLETE, spec, game in atari57_games(),
                  published=values, published_approx=approx, sticky=sticky, note=note)
    if spec is None:
        return row
    row.ours = measure(directory / game, episodes)
    row.random_here = measure(directory / f"{game}-random", episodes) if with_random else None
    if not row.ours.complete or (row.random_here is not None and not row.random_here.complete):
        row.status = INCOMPLETE
        return row
    if row.random_here is not None:
        row.above_random_here = row.ours.ci95[0] > row.random_here.ci95[1]
    random, human = values["random"], values["human"]
    if random is not None and human is not None and human != random:
        row.hns = float(human_normalised(row.ours.mean, random, human))
        row.ge_human = row.ours.mean >= human
        if row.random_here is not None and human != row.random_here.mean:
            row.hns_measured_random = float(human_normalised(row.ours.mean,
                                                             row.random_here.mean, human))
    if values["Agent57"] is not None:
        row.gt_agent57 = row.ours.mean > values["Agent57"]
    return row


def aggregates(rows: list[GameRow]) -> dict[str, Any]:
    """Median, mean and IQM of the HNS over the complete Atari-57 rows, with bootstrap CIs."""
    used = [r for r in rows if r.status == COMPLETE and r.atari57 and r.hns is not None]
    result: dict[str, Any] = {"games": [r.game for r in used], "method": METHOD}
    if not used:
        return result
    per_game = [human_normalised(np.asarray(r.ours.scores),
                                 r.published["random"], r.published["human"]) for r in used]
    for name, value in aggregate(per_game).items():
        result[name] = {"value": value.value, "ci95": list(value.ci95)}
    result["ge_human"] = sum(1 for r in used if r.ge_human)
    result["gt_agent57"] = sum(1 for r in used if r.gt_agent57)
    result["above_random_here"] = sum(1 for r in used if r.above_random_here)
    return result


def to_json(rows: list[GameRow], settings: dict[str, Any]) -> dict[str, Any]:
    return {"format": "pctagent-bench/1", **settings, "hns_from": [RANDOM_AGENT, HUMAN_AGENT],
            "games": [asdict(r) for r in rows], "aggregate": aggregates(rows)}


# -- Markdown -----------------------------------------------------------------------------------
APPROX = "≈"


def _fmt(value: float | None, approx: bool = False) -> str:
    if value is None:
        return "-"
    magnitude = abs(value)
    text = (f"{value:.2f}" if magnitude < 10 else f"{value:.1f}" if magnitude < 1000
            else f"{value:,.0f}")
    return (APPROX if approx else "") + text


def _ci(ci: list[float] | tuple[float, float] | None) -> str:
    return "-" if not ci else f"[{_fmt(ci[0])}, {_fmt(ci[1])}]"


def _mark(flag: bool | None) -> str:
    return "-" if flag is None else ("yes" if flag else "no")


def render(document: dict[str, Any]) -> str:
    """The table of a bench.json document, as Markdown."""
    protocol = document["protocol"]
    rows = document["games"]
    different = protocol != "paper"
    dagger = " †" if different else ""
    lines = [f"# pct bench: {protocol} protocol, {document['episodes']} episode(s) per game, "
             f"seeds {document['seed']}-{document['seed'] + document['episodes'] - 1}", ""]
    if document.get("max_frames"):
        lines += [f"Every episode stopped at {document['max_frames']} emulator frames: not a "
                  "full-length evaluation.", ""]
    header = ["game", "spec", "episodes", "mean", "95% CI", "random (here)", f"random{dagger}",
              f"human{dagger}", f"DQN{dagger}", f"Agent57{dagger}", f"MuZero{dagger}", "HNS",
              "HNS (random here)", "> random (here)", ">= human", "> Agent57"]
    lines += ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    skipped, sticky_lines = [], []
    for r in rows:
        if r["status"] == SKIPPED:
            skipped.append(f"{r['game']} ({r['note'] or 'no spec for this protocol'})")
            continue
        ours, here, pub, approx = r["ours"], r["random_here"], r["published"], r["published_approx"]
        name = r["game"] + ("" if r["atari57"] else " *")
        published = [_fmt(pub[c], approx[c]) for c in PUBLISHED_COLUMNS]
        random_here = "-" if here is None else (
            f"{_fmt(here['mean'])} {_ci(here['ci95'])}" if here["mean"] is not None else "-")
        if r["status"] == INCOMPLETE:
            state = [f"**incomplete** {_episodes(ours)}"
                     + (f"; random {_episodes(here)}" if here is not None else ""),
                     _fmt(ours["mean"]) if ours["mean"] is not None else "-", "-"]
            lines.append("| " + " | ".join([name, f"`{Path(r['spec']).name}`", *state,
                                            random_here,
                                            *published, "-", "-", "-", "-", "-"]) + " |")
        else:
            lines.append("| " + " | ".join([
                name, f"`{Path(r['spec']).name}`", str(ours["n"]), _fmt(ours["mean"]),
                _ci(ours["ci95"]),
                random_here, *published, _fmt(r["hns"]), _fmt(r["hns_measured_random"]),
                _mark(r.get("above_random_here")), _mark(r["ge_human"]),
                _mark(r["gt_agent57"])]) + " |")
        if r["sticky"] and protocol == "machado":
            figures = ", ".join(
                f"{s['agent']} {APPROX if s['approx'] else ''}"
                + (f"{_fmt(s['mean_range'][0])}-{_fmt(s['mean_range'][1])}" if s["mean_range"]
                   else _fmt(s["mean"])) for s in r["sticky"])
            sticky_lines.append(f"- {r['game']}: {figures}")
    lines.append("")
    lines += _aggregate_lines(document["aggregate"], rows)
    if skipped:
        lines += [f"Skipped under {protocol}: " + "; ".join(skipped) + ".", ""]
    incomplete = [r["game"] for r in rows if r["status"] == INCOMPLETE]
    if incomplete:
        lines += [f"Incomplete (failed or missing episodes; run the same command again to play "
                  f"them): {', '.join(incomplete)}. They are not aggregated.", ""]
    if different:
        lines += ["† Published columns are no-op-start figures (DQN-era protocol: up to 30 "
                  "no-ops, "
                  "no sticky actions): a different protocol from this run's sticky actions.", ""]
    if sticky_lines:
        lines += ["Published sticky-action figures, like for like with this run (Machado et al. "
                  "2018, Dopamine and others; most are returns of the last training episodes, "
                  "see pct_core/data/published.yaml):", "", *sticky_lines, ""]
    lines += ["HNS is the human-normalised score (ours - random) / (human - random), from the "
              f"published random and human rows (`{RANDOM_AGENT}` and `{HUMAN_AGENT}` of "
              "pct_core/data/published.yaml, as dqn_zoo's atari_data.py); \"HNS (random here)\" "
              "uses the random agent measured in this run instead. "
              f"{APPROX} marks a figure as commonly tabulated, not checked against the paper's "
              "table. Games marked * are not Atari-57 games: listed, not aggregated.", ""]
    return "\n".join(lines)


def _episodes(measured: dict[str, Any] | None) -> str:
    if measured is None:
        return "-"
    wanted, n, errors = measured["wanted"], measured["n"], measured["errors"]
    missing = wanted - n - errors
    parts = ([f"{errors} failed"] if errors else []) + ([f"{missing} missing"] if missing > 0
                                                         else [])
    return f"{n}/{wanted}" + (f" ({', '.join(parts)})" if parts else "")


def _aggregate_lines(agg: dict[str, Any], rows: list[dict[str, Any]]) -> list[str]:
    games = agg["games"]
    if not games:
        return ["No complete Atari-57 game with published random and human figures: no "
                "aggregate.", ""]
    parts = [f"{label} {_fmt(agg[key]['value'])} {_ci(agg[key]['ci95'])}"
             for key, label in (("median", "median"), ("iqm", "IQM"), ("mean", "mean"))]
    return [f"Across {len(games)} of the 57 Atari-57 games (the complete rows): human-normalised "
            + ", ".join(parts) + f"; >= human in {agg['ge_human']}, > Agent57 in "
            f"{agg['gt_agent57']}, clearly above the random agent measured here (95% CIs apart) "
            f"in {agg.get('above_random_here', '-')}. 95% intervals: {agg['method']}.", ""]
