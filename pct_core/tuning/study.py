"""Run a tuning study: propose candidate specs, play each like `pct eval`, keep the best.

A trial is one candidate: the original spec with the searched values written in
(its comments kept, see :mod:`pct_core.tuning.spec_text`), checked again like any
spec, and played for N episodes by :func:`pct_core.evaluation.runner.evaluate`
with the same seeds S..S+N-1 for every trial, so trials compare fairly and a
trial's score is exactly repeatable. Its score is the mean.

Trials live in an Optuna study (SQLite in a directory by default). A finished
trial is never played again: a killed run, started again with the same command,
carries on from the storage (an e-coli walk is replayed from the stored scores;
TPE and CMA-ES read the history as Optuna samplers do). Each trial's episodes are
also recorded in ``OUT/trials/<key>/episodes`` as `pct eval` records them, so a
trial killed half-way keeps its finished episodes too.
"""

from __future__ import annotations

import csv
import hashlib
import io
import json
import math
import sys
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, TextIO

from pct_core.errors import SpecError, UsageError
from pct_core.evaluation.episode import versions_of
from pct_core.evaluation.plan import make_plan
from pct_core.evaluation.runner import evaluate
from pct_core.evaluation.store import DirLock, write_atomic
from pct_core.limits import DEFAULT_LIMITS, TimeLimits
from pct_core.plugins.registry import PluginRegistry, load_plugins
from pct_core.spec.load import LoadedSpec, load_spec
from pct_core.tuning import optuna_study
from pct_core.tuning.ecoli import DEFAULT_STEP, EColiWalk
from pct_core.tuning.params import TunableParam, tunable_params
from pct_core.tuning.plot import MATPLOTLIB_MISSING, write_curves
from pct_core.tuning.spec_text import format_number, replace_values

METHODS = tuple(optuna_study.SAMPLERS)
TRIALS_CSV = "trials.csv"
CURVE = "tune-curve.png"
SUMMARY = "tune-summary.json"
TRIALS_DIR = "trials"


@dataclass(frozen=True)
class TuneSettings:
    """Everything a `pct tune` run was asked for."""

    spec: str
    protocol: str
    episodes: int
    trials: int
    method: str = "ecoli"
    seed: int | None = None
    """First episode seed (default: the spec's run.seed); every trial plays seed..seed+N-1."""
    sampler_seed: int = 0
    step: float = DEFAULT_STEP
    max_frames: int | None = None
    backend: str = "process"
    workers: int = 1
    address: str | None = None
    out: Path = Path("pct-tune")
    study: str | None = None
    params: tuple[str, ...] = ()
    command: str = ""
    limits: TimeLimits = DEFAULT_LIMITS
    """Time limits of each episode (:mod:`pct_core.limits`)."""


@dataclass
class TrialRecord:
    """One finished trial, as the CSV and the curve show it."""

    number: int
    values: dict[str, float]
    score: float | None
    error: str
    episodes: int
    wall_seconds: float
    key: str


@dataclass
class TuneOutcome:
    records: list[TrialRecord]
    ran: int
    resumed: int
    best: TrialRecord | None
    best_spec: Path | None
    files: list[Path] = field(default_factory=list)


class Tuner:
    """One study of one spec: the parameters, the storage, how a trial is played."""

    def __init__(self, settings: TuneSettings, registry: PluginRegistry | None = None,
                 loaded: LoadedSpec | None = None) -> None:
        if settings.method not in optuna_study.SAMPLERS:
            raise UsageError(f"unknown method {settings.method!r} (allowed: {', '.join(METHODS)})")
        optuna_study.import_optuna()
        self.settings = settings
        self.registry = registry if registry is not None else load_plugins()
        self.loaded: LoadedSpec = loaded if loaded is not None else load_spec(settings.spec)
        self.params: list[TunableParam] = tunable_params(self.loaded, settings.params)
        # The original, checked under the protocol: a spec that cannot play fails here, once.
        self.plan, _ = make_plan(settings.spec, settings.protocol, seed=settings.seed,
                                 max_frames=settings.max_frames, registry=self.registry,
                                 loaded=self.loaded)
        self.text = self.loaded.text  # the file as written, for the best spec's copy
        self.raw = self.loaded.located.data
        self.out = Path(settings.out)
        self.study_name = self._study_name()

    # -- identity -------------------------------------------------------------------------
    def _study_name(self) -> str:
        s = self.settings
        identity = {
            "spec_hash": self.plan.spec_hash, "protocol": s.protocol, "episodes": s.episodes,
            "seed": self.plan.seed, "max_frames": self.plan.max_frames, "method": s.method,
            "sampler_seed": s.sampler_seed,
            "params": [[p.name, p.low, p.high, p.log] for p in self.params],
            **({"step": s.step} if s.method == "ecoli" else {})}
        digest = hashlib.sha256(json.dumps(identity, sort_keys=True).encode()).hexdigest()[:10]
        return f"{self.plan.spec_name}-{s.method}-{digest}"

    @property
    def seeds(self) -> str:
        return f"{self.plan.seed}-{self.plan.seed + self.settings.episodes - 1}"

    # -- one trial ------------------------------------------------------------------------
    @staticmethod
    def written(param: TunableParam, value: float) -> str:
        """How a value is written into a candidate: 6 significant digits if that stays in range."""
        text = format_number(value, param.integer)
        if not param.low <= float(text) <= param.high:
            text = format_number(value, param.integer, digits=17)
        return text

    def played_values(self, values: dict[str, float]) -> dict[str, float]:
        """The values exactly as written into the candidate."""
        return {p.name: float(self.written(p, values[p.name])) for p in self.params}

    def candidate_text(self, values: dict[str, float]) -> str:
        return replace_values(self.text, self.raw, {
            p.path: self.written(p, values[p.name]) for p in self.params})

    def trial_key(self, values: dict[str, float]) -> str:
        text = json.dumps({p.name: self.written(p, values[p.name]) for p in self.params},
                          sort_keys=True)
        return hashlib.sha256(text.encode()).hexdigest()[:12]

    def play(self, values: dict[str, float]) -> TrialRecord:
        """Play one candidate for N episodes (the finished ones already recorded are kept)."""
        s = self.settings
        values = self.played_values(values)
        key = self.trial_key(values)
        folder = self.out / TRIALS_DIR / key
        folder.mkdir(parents=True, exist_ok=True)
        candidate = folder / "candidate.yaml"
        write_atomic(candidate, self.candidate_text(values))
        start = time.monotonic()
        try:
            plan, checked = make_plan(str(candidate), s.protocol, seed=self.plan.seed,
                                      max_frames=self.plan.max_frames, registry=self.registry)
        except SpecError as exc:  # the values make an invalid spec: a failed trial, not a crash
            return TrialRecord(-1, values, None, str(exc.problems[0]), 0, 0.0, key)
        outcome = evaluate(plan, folder / "episodes", s.episodes, backend=s.backend,
                           workers=s.workers, address=s.address, bar=False,
                           stdout=io.StringIO(), plot=False,
                           prepared=(checked, versions_of(checked, self.registry)),
                           limits=s.limits, command="pct tune")
        wall = time.monotonic() - start
        if outcome.failed:
            row = outcome.failed[0]
            return TrialRecord(-1, values, None, f"episode {row.episode}: {row.error}",
                               s.episodes, wall, key)
        latest = outcome.results.latest()
        scores = [latest[i].score for i in range(s.episodes)]
        return TrialRecord(-1, values, sum(scores) / len(scores), "", s.episodes, wall, key)

    # -- the study ------------------------------------------------------------------------
    def run(self, *, bar: bool | None = None, stdout: TextIO | None = None) -> TuneOutcome:
        """Play the study's trials until it has ``trials`` of them (resuming a stored study).

        A study in a directory (``study.db``) is locked for the run, so a second ``pct tune``
        on it says "in use" instead of racing the first; a damaged storage is one line.
        """
        s = self.settings
        url = optuna_study.storage_url(s.study, self.out)
        directory = optuna_study.storage_directory(s.study, self.out)
        lock = DirLock(directory, option="--study", holder="pct tune") if directory else None
        try:
            return self._run(url, bar=bar, stdout=stdout or sys.stdout)
        except optuna_study.storage_errors() as exc:
            raise optuna_study.damaged(url, exc) from None
        finally:
            if lock is not None:
                lock.release()

    def _run(self, url: str, *, bar: bool | None, stdout: TextIO) -> TuneOutcome:
        s = self.settings
        optuna = optuna_study.import_optuna()
        self.out.mkdir(parents=True, exist_ok=True)
        sampler = optuna_study.SAMPLERS[s.method](s.sampler_seed, self.params)
        study = optuna_study.open_study(url, self.study_name, sampler)
        optuna_study.fail_abandoned(study)
        dists = optuna_study.distributions(self.params)
        start_values = {p.name: min(p.high, max(p.low, p.start)) for p in self.params}
        finished = finished_trials(study)
        resumed = len(finished)
        if resumed:
            print(f"resuming study {self.study_name} ({url}): {resumed} of {s.trials} trial(s) "
                  "already finished", file=stdout, flush=True)
        walk = self._replay_walk(finished) if s.method == "ecoli" else None
        if walk is None and not study.trials:
            study.enqueue_trial(start_values)  # trial 0 measures the spec as it is
        records = [record_of(t, self.params) for t in finished]
        progress = TrialProgress(s.trials, records, self.params, bar=bar, out=stdout)
        ray_session = self._start_ray()
        ran = 0
        try:
            while len(records) < s.trials:
                if walk is not None:
                    point = walk.ask()
                    values = {p.name: p.from_unit(u) for p, u in zip(self.params, point)}
                    record = self.play(values)
                    study.add_trial(optuna.trial.create_trial(
                        params=record.values, distributions=dists,
                        value=record.score if record.error == "" else None,
                        state=(optuna.trial.TrialState.COMPLETE if record.error == ""
                               else optuna.trial.TrialState.FAIL),
                        user_attrs=_attrs(record)))
                    walk.tell(record.score if record.error == "" else -math.inf)
                else:
                    if started_trials(study) >= s.trials:
                        break  # another run sharing this storage has the rest under way
                    trial = study.ask(dists)
                    for k, v in optuna_study.owner_attrs().items():
                        trial.set_user_attr(k, v)
                    try:
                        record = self.play(dict(trial.params))
                    except BaseException:  # interrupted: the trial is not finished, not counted
                        study.tell(trial, state=optuna.trial.TrialState.FAIL)
                        raise
                    for k, v in _attrs(record).items():
                        trial.set_user_attr(k, v)
                    if record.error:
                        study.tell(trial, state=optuna.trial.TrialState.FAIL)
                    else:
                        study.tell(trial, record.score)
                ran += 1
                records = [record_of(t, self.params) for t in finished_trials(study)]
                progress.update(records)
                self.write_outputs(records, draw=False)
        finally:
            progress.close()
            if ray_session is not None:
                ray_session.__exit__(None, None, None)
        files, best_spec = self.write_outputs(records, draw=True)
        return TuneOutcome(records, ran, resumed, best_of(records), best_spec, files)

    def _start_ray(self) -> Any:
        """One Ray session for all trials (each `evaluate` would otherwise start its own);
        None when the backend is not Ray."""
        if self.settings.backend != "ray":
            return None
        from pct_core.evaluation.ray_session import RaySession

        session = RaySession(self.settings.address, self.settings.workers)
        session.__enter__()
        return session

    def _replay_walk(self, finished: Sequence[Any]) -> EColiWalk:
        """The e-coli walk after the stored trials: the same proposals, told the stored scores."""
        walk = EColiWalk([p.to_unit(min(p.high, max(p.low, p.start))) for p in self.params],
                         step=self.settings.step, seed=self.settings.sampler_seed)
        for trial in finished:
            point = walk.ask()
            expected = self.played_values(
                {p.name: p.from_unit(u) for p, u in zip(self.params, point)})
            stored = {name: float(v) for name, v in trial.params.items()}
            if any(not math.isclose(expected[n], stored.get(n, math.nan), rel_tol=1e-9)
                   for n in expected):
                raise UsageError(f"study {self.study_name}: trial {trial.number} is not the "
                                 "e-coli walk's next step (another run writing to the same "
                                 "study?); use a new --study")
            walk.tell(trial.value if trial.value is not None else -math.inf)
        return walk

    # -- outputs --------------------------------------------------------------------------
    def write_outputs(self, records: list[TrialRecord], *, draw: bool) -> tuple[list[Path], Path | None]:
        files = [self.out / TRIALS_CSV]
        write_atomic(files[0], trials_csv(records, self.params))
        best = best_of(records)
        best_spec = None
        if best is not None:
            best_spec = self.out / f"{Path(self.settings.spec).stem}-tuned.yaml"
            write_atomic(best_spec, self.best_header(best, records) + self.candidate_text(best.values))
            files.append(best_spec)
        summary = self.summary(records, best)
        write_atomic(self.out / SUMMARY, json.dumps(summary, indent=2) + "\n")
        files.append(self.out / SUMMARY)
        if draw and records:
            spent, best_scores = curve_of(records)
            title = (f"{self.plan.spec_name}: pct tune --method {self.settings.method}, "
                     f"{self.settings.episodes} episodes/trial, protocol {self.settings.protocol}")
            if write_curves(self.out / CURVE, {self.settings.method: (spent, best_scores)}, title):
                files.append(self.out / CURVE)
            else:
                print(f"pct tune: {MATPLOTLIB_MISSING}", file=sys.stderr)
        return files, best_spec

    def summary(self, records: list[TrialRecord], best: TrialRecord | None) -> dict[str, Any]:
        start = records[0] if records else None
        return {
            "spec_file": self.settings.spec, "study": self.study_name, "method": self.settings.method,
            "protocol": self.settings.protocol, "episodes_per_trial": self.settings.episodes,
            "seeds": self.seeds, "max_frames": self.plan.max_frames,
            "trials": len(records), "episodes_spent": sum(r.episodes for r in records),
            "wall_seconds": round(sum(r.wall_seconds for r in records), 2),
            "first_trial_score": start.score if start else None,
            "best_score": best.score if best else None,
            "best_trial": best.number if best else None,
            "best_values": best.values if best else None,
            "params": {p.name: {"low": p.low, "high": p.high, "log": p.log, "start": p.start}
                       for p in self.params},
            "command": self.settings.command,
        }

    def best_header(self, best: TrialRecord, records: list[TrialRecord]) -> str:
        s = self.settings
        changes = [f"  {p.name}: {format_number(p.start, p.integer)} -> "
                   f"{format_number(best.values[p.name], p.integer)}" for p in self.params]
        first = records[0].score
        lines = [
            f"Tuned by `pct tune` from {s.spec} (that file is unchanged).",
            f"Method {s.method}, {len(records)} trial(s) x {s.episodes} episode(s), protocol "
            f"{s.protocol}, episode seeds {self.seeds}"
            + (f", max {self.plan.max_frames} frames" if self.plan.max_frames else "") + ".",
            f"Best: trial {best.number}, mean score {best.score:.2f}"
            + (f" (the original values: {first:.2f})" if first is not None else "") + ".",
            "Tuned values (original -> tuned):", *changes,
        ]
        if s.command:
            lines.append(f"Command: {s.command}")
        return "".join(f"# {line}\n" for line in lines) + "#\n"


def finished_trials(study: Any) -> list[Any]:
    """Trials that were played to the end (complete, or failed with a recorded reason)."""
    optuna = optuna_study.import_optuna()
    states = optuna.trial.TrialState
    trials = study.get_trials(deepcopy=False, states=(states.COMPLETE, states.FAIL))
    return sorted((t for t in trials if t.state == states.COMPLETE or "error" in t.user_attrs),
                  key=lambda t: t.number)


def started_trials(study: Any) -> int:
    """Finished trials and those under way (by this run or another sharing the storage): a
    run asks for a new trial only while these are fewer than ``--trials``, so several runs on
    one study play exactly that many."""
    optuna = optuna_study.import_optuna()
    running = study.get_trials(deepcopy=False, states=(optuna.trial.TrialState.RUNNING,))
    return len(finished_trials(study)) + len(running)


def _attrs(record: TrialRecord) -> dict[str, Any]:
    return {"error": record.error, "episodes": record.episodes, "played": record.values,
            "wall_seconds": round(record.wall_seconds, 3), "key": record.key}


def record_of(trial: Any, params: list[TunableParam]) -> TrialRecord:
    attrs = trial.user_attrs
    played = attrs.get("played") or trial.params  # the values as written into the candidate
    return TrialRecord(trial.number, {p.name: float(played[p.name]) for p in params},
                       trial.value, attrs.get("error", ""), attrs.get("episodes", 0),
                       attrs.get("wall_seconds", 0.0), attrs.get("key", ""))


def best_of(records: Sequence[TrialRecord]) -> TrialRecord | None:
    scored = [r for r in records if r.score is not None]
    return max(scored, key=lambda r: (r.score, -r.number)) if scored else None


def curve_of(records: Sequence[TrialRecord]) -> tuple[list[int], list[float]]:
    """Episodes spent after each trial and the best mean score so far (trials in order)."""
    spent, best, total, top = [], [], 0, -math.inf
    for r in records:
        total += r.episodes
        if r.score is not None:
            top = max(top, r.score)
        if top > -math.inf:
            spent.append(total)
            best.append(top)
    return spent, best


def trials_csv(records: Sequence[TrialRecord], params: list[TunableParam]) -> str:
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(["trial", "score", "best_so_far", "episodes_spent", "wall_seconds",
                     *(p.name for p in params), "error", "trial_dir"])
    spent, top = 0, -math.inf
    for r in records:
        spent += r.episodes
        if r.score is not None:
            top = max(top, r.score)
        writer.writerow([r.number, "" if r.score is None else f"{r.score:.4f}",
                         "" if top == -math.inf else f"{top:.4f}", spent,
                         f"{r.wall_seconds:.2f}",
                         *(format_number(r.values[p.name], p.integer) for p in params),
                         r.error, f"{TRIALS_DIR}/{r.key}" if r.key else ""])
    return buffer.getvalue()


def describe_values(values: dict[str, float], params: list[TunableParam]) -> str:
    return ", ".join(f"{p.name} {format_number(values[p.name], p.integer)}" for p in params)


class TrialProgress:
    """A tqdm bar of trials with the best score so far on a terminal; plain lines otherwise."""

    def __init__(self, total: int, records: list[TrialRecord], params: list[TunableParam], *,
                 bar: bool | None, out: TextIO) -> None:
        self.out, self.total, self.seen, self.params = out, total, len(records), params
        self.bar = None
        if sys.stderr.isatty() if bar is None else bar:
            from tqdm import tqdm
            tqdm.monitor_interval = 0  # no monitor thread: workers are forked
            self.bar = tqdm(total=total, initial=len(records), unit="trial", desc="pct tune",
                            dynamic_ncols=True, file=sys.stderr)
            self._postfix(records)

    def _postfix(self, records: list[TrialRecord]) -> None:
        best = best_of(records)
        if self.bar is not None and best is not None:
            self.bar.set_postfix_str(f"best {best.score:.2f} (trial {best.number})")

    def update(self, records: list[TrialRecord]) -> None:
        new = records[self.seen:]
        self.seen = len(records)
        if self.bar is not None:
            self._postfix(records)
            self.bar.update(len(new))
            return
        best = best_of(records)
        for r in new:
            result = f"score {r.score:.2f}" if r.score is not None else f"FAILED {r.error}"
            tail = f"best {best.score:.2f}" if best is not None else "no score yet"
            print(f"trial {r.number}: {result}  ({describe_values(r.values, self.params)})  "
                  f"{r.wall_seconds:.1f} s  "
                  f"[{len(records)}/{self.total} trials, {tail}]", file=self.out, flush=True)

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()

