"""A `pct reorganise` run: episodes one after the other, the learnt parameters carried across.

Each episode is played under the protocol (as `pct eval` plays it: the protocol's
environment and no-op start, seeds S, S+1, ...) with a
:class:`~pct_core.control.reorganise.Reorganiser` observing every control step; it starts
from the parameters the previous episode ended with (under ``walk: episodes``, one e-coli
step from them: :mod:`pct_core.reorganisation.between`). After every episode the run writes,
atomically:

- ``reorganise.csv``: one row per finished episode (its number, seed, score, the intrinsic
  error measure, and every reorganised parameter's value at its end);
- ``learnt.yaml``: the spec with the learnt values written in (its comments kept; the
  original file is untouched), which `pct eval` plays like any spec: where the walk stands
  after its last episode, the values the next episode would start from (before its e-coli
  step, under ``walk: episodes``). That is where the last episode ended, or with the
  section's ``revert``, after a last episode the revert rejects, the best episode's values;
- ``best.yaml``: the same copy with the values of the walk's best point, the episode of
  lowest intrinsic error (:mod:`pct_core.reorganisation.best`), not the last one;
- ``run.json``: what the run is (spec, protocol, seeds, walk seed, frame cap), so that the
  same command run again continues after the last finished episode, with its parameters,
  and a different one is refused; and which episode ``best.yaml`` comes from.

The directory is locked (``DIR/.lock``) while a run plays into it.

The score is recorded for people; nothing in the reorganisation reads it. Each episode
gets a fresh agent and a walk seeded by ``(walk seed, episode)``, so a resumed run plays
exactly what an uninterrupted one would.
"""

from __future__ import annotations

import csv
import io
import json
import math
import sys
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, TextIO

import gymnasium as gym

from pct_core.binding.envs import make_env
from pct_core.control.reorganise import Knob, Reorganiser
from pct_core.errors import Path as KeyPath
from pct_core.errors import UsageError
from pct_core.evaluation.plan import EvalPlan, make_plan
from pct_core.evaluation.store import MAX_RESULTS_BYTES, DirLock, write_atomic
from pct_core.paths import InputFileError, parse_json, read_text_file
from pct_core.limits import DEFAULT_LIMITS, TimeLimits
from pct_core.play.agent import Agent
from pct_core.play.reorganise import play_reorganising, switch_units
from pct_core.plugins.registry import PluginRegistry, load_plugins
from pct_core.reorganisation.best import best_row, start_row
from pct_core.reorganisation.between import next_values
from pct_core.reorganisation.settle import rate_factor
from pct_core.spec.load import LoadedSpec, load_spec
from pct_core.spec.section_hash import matches_legacy, section_hash
from pct_core.tuning.spec_text import format_number, replace_values

MAX_RUN_BYTES = 16 * 1024 * 1024
"""The largest run.json read back (a few kB is usual): a link to a device is refused."""

CSV_FILE = "reorganise.csv"
LEARNT_FILE = "learnt.yaml"
BEST_FILE = "best.yaml"
RUN_FILE = "run.json"
FIXED_COLUMNS = ("episode", "seed", "score", "frames", "steps", "end_reason",
                 "intrinsic_error", "tumbles", "reorganisations", "measured")
"""The CSV's first columns; every reorganised parameter's value follows (by :attr:`Knob.name`)."""
OLD_FIXED_COLUMNS = FIXED_COLUMNS[:-1]
"""The first columns of a run written before ``measured``: read (its rows' ``measured`` None)
and resumed."""

EnvWrapper = Callable[[gym.Env], gym.Env]


@dataclass(frozen=True)
class ReorganiseSettings:
    """Everything a `pct reorganise` run was asked for."""

    spec: str
    protocol: str
    episodes: int
    out: Path
    seed: int | None = None
    """Seed of episode 0 (default: the spec's run.seed); episode i plays seed + i."""
    walk_seed: int | None = None
    """Seed of the walk's directions (default: the spec's reorganisation.seed)."""
    max_frames: int | None = None
    limits: TimeLimits = DEFAULT_LIMITS
    command: str = ""


@dataclass(frozen=True)
class EpisodeRow:
    """One finished episode of the run, as ``reorganise.csv`` records it."""

    episode: int
    seed: int
    score: float
    frames: int
    steps: int
    end_reason: str
    intrinsic_error: float
    tumbles: int
    reorganisations: int
    values: dict[str, float] = field(default_factory=dict)
    errors: dict[str, float] = field(default_factory=dict)
    """Each group's mean squared error (columns ``error.<group>``)."""
    measured: int | None = None
    """The steps the episode measured (the gate's open steps; every step without a gate);
    None for a row of a run written before the column (its cell empty)."""

    def cells(self, names: list[str], groups: list[str]) -> list[str]:
        return [str(self.episode), str(self.seed), repr(self.score), str(self.frames),
                str(self.steps), self.end_reason, repr(self.intrinsic_error), str(self.tumbles),
                str(self.reorganisations), "" if self.measured is None else str(self.measured),
                *(repr(self.errors[g]) for g in groups),
                *(repr(self.values[n]) for n in names)]


class Reorganisation:
    """One reorganisation run of one spec under one protocol, into one directory."""

    def __init__(self, settings: ReorganiseSettings, registry: PluginRegistry | None = None,
                 env_wrapper: EnvWrapper | None = None,
                 loaded: LoadedSpec | None = None) -> None:
        self.settings = settings
        self.registry = registry if registry is not None else load_plugins()
        loaded = loaded if loaded is not None else load_spec(settings.spec)
        self.plan, self.checked = make_plan(settings.spec, settings.protocol, seed=settings.seed,
                                            max_frames=settings.max_frames,
                                            registry=self.registry, loaded=loaded)
        section = self.checked.spec.reorganisation
        if section is None:
            raise UsageError(f"{settings.spec}: no reorganisation: section to say which units "
                             "reorganise (see docs/reorganisation.md)")
        self.section = section
        self.walk_seed = section.seed if settings.walk_seed is None else settings.walk_seed
        self.env_wrapper = env_wrapper
        """Wraps the environment (a test zeroes its reward with one); None: as made."""
        self.text = loaded.text  # the file as written, for the learnt spec's copy
        self.raw = loaded.located.data
        self.out = Path(settings.out)
        reorganiser = self._new_reorganiser(Agent(self.checked))
        self.knobs = reorganiser.knobs
        self.names = [k.name for k in self.knobs]
        self.group_knobs = reorganiser.groups()
        self.groups = list(self.group_knobs)  # the CSV's error.<group> columns, in order

    def _new_reorganiser(self, agent: Agent) -> Reorganiser:
        try:
            return Reorganiser(self.section, agent.hierarchy, seed=self.walk_seed,
                               fixed=switch_units(self.checked))
        except ValueError as exc:
            raise UsageError(f"{self.settings.spec}: reorganisation: {exc}") from None

    # -- identity and files ---------------------------------------------------------------
    def identity(self) -> dict[str, Any]:
        """What two runs must share to be one run (resumable into one directory)."""
        plan: EvalPlan = self.plan
        return {"spec_hash": plan.spec_hash, "protocol": plan.protocol, "seed": plan.seed,
                "noop_max": plan.noop_max, "max_frames": plan.max_frames,
                "walk_seed": self.walk_seed,
                "reorganisation_section": section_hash(self.section)}

    def finished(self) -> list[EpisodeRow]:
        """The episodes ``out`` already holds (after checking it is this run's directory)."""
        run_file, csv_file = self.out / RUN_FILE, self.out / CSV_FILE
        if not run_file.exists():
            if csv_file.exists():
                raise UsageError(f"--out {self.out}: {CSV_FILE} without {RUN_FILE}: not a "
                                 "pct reorganise directory (choose another --out)")
            return []
        try:
            recorded = self._recorded_run()["identity"]
        except (InputFileError, ValueError, KeyError, TypeError) as exc:
            raise UsageError(f"--out {self.out}: unreadable {RUN_FILE} "
                             f"({' '.join(str(exc).split())})") from None
        if not isinstance(recorded, dict):
            raise UsageError(f"--out {self.out}: unreadable {RUN_FILE} (its identity is not a "
                             "mapping); choose another --out")
        if "reorganisation" in recorded and matches_legacy(self.section,
                                                           recorded["reorganisation"]):
            # written by an earlier release, whose hash counted the keys at their defaults
            recorded = {**{k: v for k, v in recorded.items() if k != "reorganisation"},
                        "reorganisation_section": section_hash(self.section)}
        if recorded != self.identity():
            differs = sorted(k for k in set(recorded) | set(self.identity())
                             if recorded.get(k) != self.identity().get(k))
            raise UsageError(f"--out {self.out} holds another reorganisation run (it differs "
                             f"in: {', '.join(differs)}); choose another --out")
        return read_rows(csv_file, self.names, self.groups) if csv_file.exists() else []

    def _recorded_run(self) -> Any:
        """``run.json`` as written (InputFileError, ValueError when it cannot be read)."""
        return parse_json(read_text_file(self.out / RUN_FILE, kind="run file", pipes=False,
                                         limit=MAX_RUN_BYTES))

    def _write(self, rows: list[EpisodeRow], values: dict[tuple[str, str, str | None], Any]
               ) -> None:
        self.out.mkdir(parents=True, exist_ok=True)
        text = io.StringIO()
        writer = csv.writer(text, lineterminator="\n")
        writer.writerow(columns(self.names, self.groups))
        writer.writerows(row.cells(self.names, self.groups) for row in rows)
        write_atomic(self.out / CSV_FILE, text.getvalue())
        home = self._home(rows)
        if home is None or home is rows[-1]:
            write_atomic(self.out / LEARNT_FILE, self.learnt_text(rows, values))
        else:
            self._write_reverted(rows, home)
        self._write_best(rows)

    def _home(self, rows: list[EpisodeRow]) -> EpisodeRow | None:
        """Where the walk stands after ``rows``: the row whose values the next episode starts
        (or steps) from, the last one or, after a last one the section's ``revert`` rejects,
        the best (:func:`~pct_core.reorganisation.best.start_row`)."""
        revert = self.section.revert
        above, below = (revert.above, revert.below) if revert is not None else (None, None)
        return start_row(rows, above, below)

    def _write_reverted(self, rows: list[EpisodeRow], home: EpisodeRow) -> None:
        """``learnt.yaml`` after a last episode that the revert sends the walk back from: the
        values of episode ``home`` (the best), where the walk goes on from."""
        last, revert = rows[-1], self.section.revert
        above = f" ({revert.above:g})" if revert is not None else ""
        header = (f"# The walk went back: episode {last.episode}'s intrinsic error "
                  f"({last.intrinsic_error:.6g}) is above revert.above{above} x the best's "
                  f"({home.intrinsic_error:.6g}), so these are the values "
                  f"episode {home.episode} (seed {home.seed}) ended with, where the walk goes "
                  "on from; a score played no part in the choice.\n")
        write_atomic(self.out / LEARNT_FILE, header + self.values_text(rows, home))

    def _write_best(self, rows: list[EpisodeRow], command: str | None = None) -> None:
        """``best.yaml`` from the rows (none if no episode measured a step) and ``run.json``
        saying which episode it comes from (and ``command``, default this run's)."""
        best = best_row(rows)
        if best is not None:
            write_atomic(self.out / BEST_FILE, self.best_text(rows, best))
        home = self._home(rows)
        write_atomic(self.out / RUN_FILE, json.dumps(
            {"identity": self.identity(), "spec": self.settings.spec,
             "command": self.settings.command if command is None else command,
             "best": best_summary(best),
             "learnt_episode": None if home is None else home.episode},
            indent=2) + "\n")

    def best_text(self, rows: list[EpisodeRow], best: EpisodeRow) -> str:
        """The spec's text with the values episode ``best`` ended with written in."""
        header = (f"# The walk's best point: the values episode {best.episode} (seed "
                  f"{best.seed}) ended with, the lowest intrinsic error "
                  f"({best.intrinsic_error:.6g}) of episodes 0..{rows[-1].episode}; a score "
                  "played no part in the choice.\n")
        return header + self.values_text(rows, best)

    def values_text(self, rows: list[EpisodeRow], row: EpisodeRow) -> str:
        """The learnt spec's text with the values episode ``row`` ended with: put into a fresh
        agent as a resumed episode starts from them, so a limit keeps its centre."""
        agent = Agent(self.checked)
        reorganiser = self._new_reorganiser(agent)
        reorganiser.set_values(row.values)
        return self.learnt_text(rows, learnt_values(agent, self.knobs))

    def learnt_text(self, rows: list[EpisodeRow],
                    values: dict[tuple[str, str, str | None], Any]) -> str:
        """The spec's text with the learnt values written in, and a header saying whence."""
        replaced: dict[KeyPath, str] = {}
        short: dict[str, dict[str, float]] = {}
        """Units whose perception is written as a signal name: their weights, written whole."""
        for (unit, kind, key), value in values.items():
            if kind == "weight" and isinstance(self._written_perception(unit), str):
                short.setdefault(unit, {})[str(key)] = value
                continue
            if kind == "gain":
                replaced[("units", unit, "gain")] = format_number(value, digits=17)
            elif kind == "limit":
                low, high = value
                replaced[("units", unit, "output", "limit", 0)] = format_number(low, digits=17)
                replaced[("units", unit, "output", "limit", 1)] = format_number(high, digits=17)
            else:
                replaced[("units", unit, "perception", "signals", key)] = format_number(
                    value, digits=17)  # type: ignore[index]
        for unit, weights in short.items():
            pairs = ", ".join(f"{name}: {format_number(w, digits=17)}"
                              for name, w in weights.items())
            replaced[("units", unit, "perception")] = f"{{signals: {{{pairs}}}}}"
        seeds = (f"seeds {rows[0].seed}..{rows[-1].seed}" if rows else "no episodes")
        header = (f"# Learnt by pct reorganise from {self.settings.spec} over {len(rows)} "
                  f"episode(s) ({seeds}, protocol {self.plan.protocol}, walk seed "
                  f"{self.walk_seed}); the original is untouched.\n")
        return header + replace_values(self.text, self.raw, replaced)

    def _written_perception(self, unit: str) -> Any:
        """``unit``'s perception as the file writes it (a signal name, a mapping, a number)."""
        units = self.raw.get("units") if isinstance(self.raw, dict) else None
        written = units.get(unit) if isinstance(units, dict) else None
        return written.get("perception") if isinstance(written, dict) else None

    # -- playing ----------------------------------------------------------------------------
    def run(self, stdout: TextIO | None = None) -> list[EpisodeRow]:
        """Play the episodes not yet in ``out``; return every finished episode's row."""
        stdout = stdout if stdout is not None else sys.stdout
        self.out.mkdir(parents=True, exist_ok=True)
        lock = DirLock(self.out, holder="pct reorganise")  # one run per directory at a time
        try:
            return self._run(stdout)
        finally:
            lock.release()

    def _run(self, stdout: TextIO) -> list[EpisodeRow]:
        rows = self.finished()
        if len(rows) >= self.settings.episodes:
            print(f"{len(rows)} episode(s) already finished in {self.out}: nothing to play",
                  file=stdout, flush=True)
            if rows:
                home = self._home(rows)
                if home is not None and home is not rows[-1]:
                    self._write_reverted(rows, home)  # finished before learnt.yaml went back
                recorded = self._recorded_run()  # read by finished() a moment ago
                command = recorded.get("command") if isinstance(recorded, dict) else None
                # best.yaml and run.json as the rows say, the run's own command kept
                self._write_best(rows, command if isinstance(command, str) else None)
            return rows
        if rows:
            print(f"resuming after episode {rows[-1].episode} ({len(rows)} finished)",
                  file=stdout, flush=True)
        env = make_env(self.checked.spec.env)
        if self.env_wrapper is not None:
            env = self.env_wrapper(env)
        try:
            for episode in range(len(rows), self.settings.episodes):
                row, learnt = self._play(env, episode, self._start_values(rows, stdout), rows)
                rows.append(row)
                self._write(rows, learnt)
                print(describe_row(row, self.knobs), file=stdout, flush=True)
        finally:
            env.close()
        return rows

    def _start_values(self, rows: list[EpisodeRow], stdout: TextIO) -> dict[str, float]:
        """The values the next episode starts from (empty: the spec's own): where the last
        ended, or with the section's ``revert`` the best episode's after a bad last one; under
        ``walk: episodes``, one e-coli step from there (:mod:`~pct_core.reorganisation.between`)."""
        start = self._home(rows)
        if start is None:
            return {}
        between = self.section.walk == "episodes"
        revert = self.section.revert
        if revert is not None and start is not rows[-1]:
            print(f"episode {rows[-1].episode}'s intrinsic error {rows[-1].intrinsic_error:.4g}"
                  f" is above {revert.above:g} x the best's ({start.intrinsic_error:.4g}): episode "
                  f"{len(rows)} {'steps' if between else 'starts'} from episode "
                  f"{start.episode}'s values", file=stdout, flush=True)
        if between:
            return next_values(self.section, self.group_knobs, rows, self.walk_seed)
        return dict(start.values)

    def _play(self, env: gym.Env, episode: int, values: dict[str, float],
              before: list[EpisodeRow]
              ) -> tuple[EpisodeRow, dict[tuple[str, str, str | None], Any]]:
        """Episode ``episode`` from the parameters ``values`` (empty: the spec's own), its rate
        settled by the episodes ``before`` it (the section's ``settle``)."""
        agent = Agent(self.checked)
        reorganiser = self._new_reorganiser(agent)
        reorganiser.set_values(values)
        seed = self.plan.seed + episode
        factor = rate_factor(self.section.settle,
                             [(row.intrinsic_error, row.measured) for row in before])
        result = play_reorganising(env, agent, reorganiser, seed, episode,
                                   rate_factor=factor, noop_max=self.plan.noop_max,
                                   max_frames=self.plan.max_frames,
                                   limits=self.settings.limits)
        row = EpisodeRow(episode=episode, seed=seed, score=result.score, frames=result.frames,
                         steps=result.steps, end_reason=result.end_reason,
                         intrinsic_error=reorganiser.mean_error, tumbles=reorganiser.tumbles,
                         reorganisations=reorganiser.reorganisations,
                         values=reorganiser.values(), errors=reorganiser.group_errors(),
                         measured=reorganiser.measured_steps)
        return row, learnt_values(agent, reorganiser.knobs)


def learnt_values(agent: Agent, knobs: list[Knob]) -> dict[tuple[str, str, str | None], Any]:
    """What the learnt spec writes for each knob: a gain or weight, or a limit's (low, high)."""
    hierarchy, values = agent.hierarchy, {}
    for knob in knobs:
        if knob.kind == "limit":
            function: Any = hierarchy.units[knob.unit].function  # one with low and high
            values[(knob.unit, knob.kind, knob.key)] = (function.low, function.high)
        else:
            values[(knob.unit, knob.kind, knob.key)] = hierarchy.parameter(knob.unit, knob.kind,
                                                                           knob.key)
    return values


def best_summary(best: EpisodeRow | None) -> dict[str, Any] | None:
    """What run.json says of the episode ``best.yaml`` comes from (None: no best.yaml)."""
    if best is None:
        return None
    return {"file": BEST_FILE, "episode": best.episode, "seed": best.seed,
            "intrinsic_error": best.intrinsic_error, "measured": best.measured,
            "values": dict(best.values)}


def columns(names: list[str], groups: list[str], fixed: tuple[str, ...] = FIXED_COLUMNS
            ) -> list[str]:
    """The CSV's columns: the fixed ones, each group's error, each parameter's value."""
    return [*fixed, *(f"error.{g}" for g in groups), *names]


def read_rows(file: Path, names: list[str], groups: list[str]) -> list[EpisodeRow]:
    """The rows of a ``reorganise.csv`` written for the parameters ``names`` and ``groups``."""
    try:
        reader = csv.reader(io.StringIO(read_text_file(file, kind="results file", pipes=False,
                                                       limit=MAX_RESULTS_BYTES), newline=""))
        header = next(reader, None)
        lines = list(reader)
    except (InputFileError, csv.Error) as exc:
        raise UsageError(f"{file}: {' '.join(str(exc).split())}; fix or remove the file "
                         "(or choose another --out)") from None
    known = next((f for f in (FIXED_COLUMNS, OLD_FIXED_COLUMNS)
                  if header == columns(names, groups, f)), None)
    if known is None:
        raise UsageError(f"{file}: its columns are not this run's (choose another --out)")
    rows = []
    for number, cells in enumerate(lines, start=2):
        try:
            fixed = dict(zip(known, cells))
            errors = {g: float(v) for g, v in zip(groups, cells[len(known):])}
            values = {n: float(v) for n, v in zip(names, cells[len(known) + len(groups):])}
            measured = fixed.get("measured", "")
            if len(cells) != len(header) or not all(map(math.isfinite, values.values())):
                raise ValueError("wrong number of cells")
            rows.append(EpisodeRow(
                episode=int(fixed["episode"]), seed=int(fixed["seed"]),
                score=float(fixed["score"]), frames=int(fixed["frames"]),
                steps=int(fixed["steps"]), end_reason=fixed["end_reason"],
                intrinsic_error=float(fixed["intrinsic_error"]), tumbles=int(fixed["tumbles"]),
                reorganisations=int(fixed["reorganisations"]), values=values, errors=errors,
                measured=int(measured) if measured else None))
        except ValueError as exc:
            raise UsageError(f"{file}:{number}: not a row of this run ({exc})") from None
        if rows[-1].episode != len(rows) - 1:
            raise UsageError(f"{file}:{number}: episode {rows[-1].episode}, expected "
                             f"{len(rows) - 1}")
    return rows


def describe_row(row: EpisodeRow, knobs: list[Knob]) -> str:
    """One line per episode for people."""
    values = ", ".join(f"{k.name} {row.values[k.name]:.4g}" for k in knobs)
    return (f"episode {row.episode} (seed {row.seed}): score {row.score:g}, {row.frames} frames, "
            f"intrinsic error {row.intrinsic_error:.4g}, {row.tumbles} tumble(s) in "
            f"{row.reorganisations} step(s); {values}")


__all__ = ["BEST_FILE", "EpisodeRow", "Reorganisation", "ReorganiseSettings", "read_rows"]
