"""Run an evaluation into a results directory: resume, play, record, summarize, draw."""

from __future__ import annotations

import json
import sys
import time
from contextlib import ExitStack
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, TextIO

from pct_core.evaluation import backends
from pct_core.evaluation.agents import agent_kind
from pct_core.evaluation.plan import EvalPlan
from pct_core.evaluation.plot import MATPLOTLIB_MISSING, write_histogram
from pct_core.evaluation.stats import summarize
from pct_core.evaluation.store import (
    EPISODES,
    HISTOGRAM,
    SPEC_COPY,
    SUMMARY,
    Episode,
    ResultsDir,
    write_atomic,
)
from pct_core.games import game_facts
from pct_core.limits import DEFAULT_LIMITS, TimeLimits, sigterm_interrupts
from pct_core.play.runner import describe_end

SUMMARY_EVERY_SECONDS = 2.0


def replay_command(results_path: Path, seed: int, plan: EvalPlan | None = None) -> str:
    """The command that plays the episode with ``seed`` alone (``pct run`` for a hierarchy)."""
    if plan is None:
        return f"pct run {results_path / SPEC_COPY} --seed {seed}"
    return agent_kind(plan.agent).replay(results_path, plan, seed)


def format_row(row: Episode) -> str:
    head = f"episode {row.episode} (seed {row.seed}):"
    if not row.ok:
        return f"{head} ERROR {row.error}"
    return (f"{head} score {row.score:g}  frames {row.frames}  lives lost {row.lives_lost}  "
            f"{row.wall_seconds:.2f} s  ({describe_end(row.end_reason)})")


class Progress:
    """Per-episode progress: a tqdm bar on a terminal, plain lines otherwise."""

    def __init__(self, total: int, done: int, mean: float | None, *, bar: bool | None = None,
                 out: TextIO | None = None, desc: str = "pct eval") -> None:
        self.out = out or sys.stdout
        self.total, self.done = total, done
        self.label = ""
        """Put before each row and the mean (``pct bench``: the game being played)."""
        use_bar = sys.stderr.isatty() if bar is None else bar
        self.bar = None
        if use_bar:
            from tqdm import tqdm
            tqdm.monitor_interval = 0  # no monitor thread: workers may be forked mid-run
            self.bar = tqdm(total=total, initial=done, unit="episode", dynamic_ncols=True,
                            desc=desc, file=sys.stderr)
            self._postfix(mean)

    def _postfix(self, mean: float | None, refresh: bool = True) -> None:
        if self.bar is not None and mean is not None:
            self.bar.set_postfix_str(f"{self.label}mean score {mean:.2f}", refresh=refresh)

    def update(self, row: Episode, mean: float | None) -> None:
        self.done += 1
        if self.bar is not None:
            if not row.ok:
                self.bar.write(self.label + format_row(row), file=sys.stderr)
            self._postfix(mean, refresh=False)
            self.bar.update(1)
            return
        tail = f"  [{self.done}/{self.total} done" + (f", mean {mean:.2f}]" if mean is not None
                                                      else "]")
        print(self.label + format_row(row) + tail, file=self.out, flush=True)

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()


@dataclass
class EvalOutcome:
    results: ResultsDir
    summary: dict[str, Any]
    ran: int
    skipped: int
    histogram: bool
    failed: list[Episode] = field(default_factory=list)
    """Requested episodes whose current row is an error."""
    frames_played: int = 0
    """Emulator frames of the episodes played by this call (not those resumed)."""
    play_seconds: float = 0.0
    """Wall time this call spent playing them (all workers together: elapsed, not summed)."""

    @property
    def frames_per_second(self) -> float | None:
        """Emulator frames per second of wall time over this call's episodes (None: none played)."""
        if not self.frames_played or self.play_seconds <= 0:
            return None
        return self.frames_played / self.play_seconds


def summary_document(plan: EvalPlan, results: ResultsDir, episodes: list[Episode],
                     requested: int | None = None) -> dict[str, Any]:
    """``summary.json``: the plan, the statistics of the episodes, and how many were asked for
    (``requested``: ``pct report`` marks a run with fewer finished as incomplete)."""
    summary = summarize(episodes, plan.game)
    return {
        "spec_name": plan.spec_name, "spec_file": plan.spec_file, "spec_hash": plan.spec_hash,
        "agent": plan.agent, "protocol": plan.protocol, "game": plan.game, "env_id": plan.env_id,
        "env_kwargs": plan.env_kwargs, "seed": plan.seed, "noop_max": plan.noop_max,
        "max_frames": plan.max_frames, **({"requested": requested} if requested else {}),
        **summary,
        "replay": replay_command(results.path, plan.seed, plan).replace(
            f"--seed {plan.seed}", f"--seed {plan.seed}+EPISODE"),
        "updated": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
    }


def evaluate(plan: EvalPlan, out: str | Path, episodes: int, *, backend: str = "process",
             workers: int = 1, address: str | None = None, bar: bool | None = None,
             stdout: TextIO | None = None, plot: bool = True,
             prepared: tuple[Any, str] | None = None,
             progress: Progress | None = None,
             limits: TimeLimits = DEFAULT_LIMITS, command: str = "pct eval") -> EvalOutcome:
    """Make sure episodes 0..episodes-1 of ``plan`` are in ``out``; play the missing ones.

    ``prepared`` is what the plan's agent kind prepares (for a hierarchy, its
    checked spec) and the versions string, already made in this process (see
    :class:`~pct_core.evaluation.episode.EpisodePlayer`). ``progress`` is a
    display shared with other evaluations (``pct bench``): it is updated, not
    made or closed, here. ``limits``: see :mod:`pct_core.limits`. ``command`` names the
    command in what is printed to stderr (``pct tune`` and ``pct bench`` evaluate too).
    """
    stdout = stdout or sys.stdout
    engine = backends.backend_named(backend)
    engine.check()  # a missing extra is a usage error before anything is written
    results = ResultsDir.open(out, plan)
    try:
        return _evaluate(plan, results, episodes, engine=engine, workers=workers,
                         address=address, bar=bar, stdout=stdout, plot=plot, prepared=prepared,
                         shared=progress, limits=limits, command=command)
    finally:
        results.close()


def _evaluate(plan: EvalPlan, results: ResultsDir, episodes: int, *, engine: backends.Backend,
              workers: int, address: str | None, bar: bool | None, stdout: TextIO, plot: bool,
              prepared: tuple[Any, str] | None, shared: Progress | None,
              limits: TimeLimits, command: str) -> EvalOutcome:
    write_atomic(results.path / SPEC_COPY, plan.spec_yaml(episodes))
    finished = results.finished()
    todo = [(i, plan.seed + i) for i in range(episodes) if i not in finished]
    skipped = episodes - len(todo)
    if skipped:
        print(f"resuming {results.path}: {skipped} of {episodes} episode(s) already finished, "
              f"{len(todo)} to play", file=stdout, flush=True)
    latest = results.latest()
    last_summary = [0.0]

    def ok_mean() -> float | None:
        scores = [r.score for r in latest.values() if r.ok]
        return sum(scores) / len(scores) if scores else None

    def write_summary() -> dict[str, Any]:
        document = summary_document(plan, results, list(latest.values()), episodes)
        text = json.dumps(document, indent=2, allow_nan=False)  # strict JSON: no NaN
        write_atomic(results.path / SUMMARY, text + "\n")
        last_summary[0] = time.monotonic()
        return document

    sigterm = ExitStack()  # SIGTERM (a batch system stopping the job) stops it like Ctrl-C
    sigterm.enter_context(sigterm_interrupts())
    if shared is not None:
        progress = shared
    else:
        progress = Progress(episodes, skipped, ok_mean(), bar=bar, out=stdout) if todo else None
    ran = 0
    frames_played = 0
    play_start = time.perf_counter()
    interrupted = False
    writer = results.writer()
    try:
        def emit(raw: dict[str, Any]) -> None:
            nonlocal ran, frames_played
            row = writer.write(raw)
            results.rows.append(row)
            latest[row.episode] = row
            ran += 1
            frames_played += row.frames or 0
            if progress is not None:
                progress.update(row, ok_mean())
            if time.monotonic() - last_summary[0] >= SUMMARY_EVERY_SECONDS:
                write_summary()

        if todo:
            engine.run(backends.Work(plan, todo, emit, workers=workers, address=address,
                                     prepared=prepared, limits=limits))
    except KeyboardInterrupt:
        interrupted = True
        raise
    finally:
        sigterm.close()
        play_seconds = time.perf_counter() - play_start
        writer.close()
        if progress is not None and shared is None:
            progress.close()
        document = write_summary()
        scores = [r.score for r in latest.values() if r.ok]
        title = (f"{plan.spec_name}: {plan.env_id}, protocol {plan.protocol}, "
                 f"{len(scores)} episode(s)")
        drawn = plot and write_histogram(results.path / HISTOGRAM, scores, document, title,
                                         lowest=game_facts(plan.game).min_score)
        if plot and not drawn:
            print(f"{command}: {MATPLOTLIB_MISSING}", file=sys.stderr)
        if interrupted:
            kept = sum(1 for r in latest.values() if r.ok)
            print(f"{command}: {kept} finished episode(s) are kept in {results.path / EPISODES}; "
                  "run the same command again to resume", file=sys.stderr)
    failed = [latest[i] for i in range(episodes) if i in latest and not latest[i].ok]
    return EvalOutcome(results, document, ran, skipped, drawn, failed, frames_played,
                       play_seconds if ran else 0.0)
