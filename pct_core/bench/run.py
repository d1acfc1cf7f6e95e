"""Playing a benchmark: every game's spec and the random agent, through the eval runner.

Every game is an ordinary ``pct eval`` into ``DIR/<Game>`` (and the random
agent into ``DIR/<Game>-random``), played by
:func:`pct_core.evaluation.runner.evaluate` on the chosen backend, so a
directory made beforehand by ``pct eval ... --out DIR/<Game>`` with the same
settings is resumed, and rerunning the same ``pct bench`` plays nothing that
has finished. All plans are made (and every spec checked) before the first
episode is played; one progress display counts the episodes of the whole set.
"""

from __future__ import annotations

import json
import sys
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any, TextIO

from pct_core.bench.chart import MATPLOTLIB_MISSING, write_chart
from pct_core.bench.manifest import Manifest
from pct_core.bench.table import game_row, render, to_json
from pct_core.errors import UsageError
from pct_core.evaluation.agents import HIERARCHY, RANDOM
from pct_core.evaluation.plan import EvalPlan
from pct_core.evaluation.runner import Progress, evaluate
from pct_core.evaluation.setup import plan_of
from pct_core.evaluation.store import MANIFEST, ResultsDir, check_same_evaluation, write_atomic
from pct_core.limits import DEFAULT_LIMITS, TimeLimits
from pct_core.paths import InputFileError, parse_json, read_text_file
from pct_core.plugins.registry import PluginRegistry
from pct_core.spec.load import LoadedSpec, load_spec

BENCH_JSON, BENCH_MD, BENCH_PNG = "bench.json", "bench.md", "bench.png"
MAX_BENCH_BYTES = 64 * 1024 * 1024
"""The largest bench.json read: far more than a benchmark of every Atari game writes."""


@dataclass(frozen=True)
class Selected:
    """A game of the benchmark and its spec under the protocol (None: skipped, with why)."""

    game: str
    spec: str | None
    note: str = ""


def from_manifest(manifest: Manifest, protocol: str) -> list[Selected]:
    return [Selected(g.game, str(g.spec_for(protocol)) if g.spec_for(protocol) else None,
                     "" if g.spec_for(protocol) else
                     f"no {protocol} spec in {manifest.file.name}")
            for g in manifest.games]


@dataclass(frozen=True)
class Job:
    """One evaluation of the benchmark: a game's spec or its random agent."""

    game: str
    agent: str
    plan: EvalPlan
    prepared: tuple[Any, str]
    out: Path


def results_dir(directory: Path, game: str, agent: str) -> Path:
    return directory / (game if agent == HIERARCHY else f"{game}-{agent}")


def make_jobs(selected: list[Selected], directory: Path, protocol: str, *, seed: int,
              max_frames: int | None, force: bool, with_random: bool,
              registry: PluginRegistry,
              loaded_specs: Mapping[str, LoadedSpec] | None = None) -> list[Job]:
    """Every evaluation to run, planned (and checked) now; refuses foreign results directories.

    Each spec is read once: from ``loaded_specs`` if the caller has read it
    already, else here, and that one reading plans the hierarchy and the random
    agent.
    """
    jobs = []
    for item in selected:
        if item.spec is None:
            continue
        loaded = (loaded_specs or {}).get(item.spec) or load_spec(item.spec)
        for agent in (HIERARCHY, RANDOM) if with_random else (HIERARCHY,):
            plan, prepared = plan_of(item.spec, agent, protocol, seed=seed,
                                     max_frames=max_frames, force=force, registry=registry,
                                     loaded=loaded)
            out = results_dir(directory, item.game, agent)
            if (out / MANIFEST).exists():
                check_same_evaluation(out, ResultsDir.read(out).manifest, plan)
            jobs.append(Job(item.game, agent, plan, prepared, out))
    return jobs


def finished_count(job: Job, episodes: int) -> int:
    if not (job.out / MANIFEST).exists():
        return 0
    return len({i for i in ResultsDir.read(job.out).finished() if i < episodes})


def play(jobs: list[Job], episodes: int, *, backend: str, workers: int | None,
         address: str | None, bar: bool | None, stdout: TextIO,
         limits: TimeLimits = DEFAULT_LIMITS) -> list[Any]:
    """Run every job's missing episodes, one progress display over them all."""
    done = sum(finished_count(job, episodes) for job in jobs)
    total = episodes * len(jobs)
    progress = Progress(total, done, None, bar=bar, out=stdout, desc="pct bench")
    outcomes = []
    try:
        for job in jobs:
            progress.label = f"{job.game}{'' if job.agent == HIERARCHY else ' ' + job.agent}: "
            outcomes.append(evaluate(job.plan, job.out, episodes, backend=backend,
                                     workers=workers, address=address, bar=bar, stdout=stdout,
                                     plot=False, prepared=job.prepared, progress=progress,
                                     limits=limits, command="pct bench"))
    finally:
        progress.close()
    return outcomes


def write_table(directory: Path, selected: list[Selected], settings: dict[str, Any], *,
                stdout: TextIO | None = None, chart: bool = True) -> dict[str, Any]:
    """Compute the table from the results directories; write bench.json, bench.md, bench.png."""
    episodes = settings["episodes"]
    rows = [game_row(s.game, s.spec, directory, episodes, settings["random"], s.note)
            for s in selected]
    document = to_json(rows, {**settings, "selected": [vars(s) for s in selected]})
    write_atomic(directory / BENCH_JSON, json.dumps(document, indent=2, allow_nan=False) + "\n")
    text = render(document)
    write_atomic(directory / BENCH_MD, text)
    if chart and not write_chart(directory / BENCH_PNG, document):
        print(f"pct bench: {MATPLOTLIB_MISSING}", file=sys.stderr)
    return document


def read_table(directory: Path) -> str:
    """The table of a bench directory, recomputed from its results directories (``pct report``)."""
    file = directory / BENCH_JSON
    try:
        document = parse_json(read_text_file(file, kind="bench file", limit=MAX_BENCH_BYTES,
                                             pipes=False))
        selected = [Selected(**s) for s in document["selected"]]
        settings = {k: document[k] for k in SETTINGS}
    except (InputFileError, ValueError, KeyError, TypeError) as exc:
        raise UsageError(f"{file}: not a usable pct bench file ({' '.join(str(exc).split())}); "
                         "run the pct bench command again to rewrite it") from None
    rows = [game_row(s.game, s.spec, directory, settings["episodes"], settings["random"], s.note)
            for s in selected]
    return render(to_json(rows, {**settings, "selected": document["selected"]}))


SETTINGS = ("protocol", "seed", "episodes", "max_frames", "random", "manifest")
"""What bench.json records of the command, besides the games."""


def is_bench_dir(path: Path) -> bool:
    return (path / BENCH_JSON).is_file()
