"""A results directory: ``run.json`` (what was evaluated), ``episodes.csv`` (one row per episode).

Rows are appended, flushed and fsynced one at a time, so an interrupted or
killed evaluation loses no finished episode. A directory is resumed only by
the same evaluation (same :meth:`EvalPlan.identity`); anything else is refused
with a one-line :class:`~pct_core.errors.UsageError`.
"""

from __future__ import annotations

import csv
import io
import json
import math
import os
import socket
import sys
import time
import weakref
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

from pct_core import __version__
from pct_core.errors import UsageError
from pct_core.evaluation.plan import EvalPlan
from pct_core.paths import (
    PROBE_PREFIX,
    TEMP_SUFFIX,
    InputFileError,
    check_output_dir,
    parse_json,
    read_text_file,
    write_output,
)
from pct_core.play.runner import END_REASONS, ERROR, end_reason

FORMAT = "pctagent-eval/1"
MANIFEST = "run.json"
EPISODES = "episodes.csv"
SUMMARY = "summary.json"
HISTOGRAM = "scores.png"
SPEC_COPY = "spec.yaml"
LOCK = ".lock"

FIELDS = ("episode", "seed", "status", "score", "noops", "frames", "steps", "lives_lost",
          "terminated", "truncated", "wall_seconds", "error", "spec_hash", "versions", "worker",
          "peak_rss_mb", "end_reason")
LEGACY_FIELDS = FIELDS[:-1]
"""The header before ``end_reason`` was added (pctagent 0.1.0): still read, upgraded on resume."""
_INT_FIELDS = ("noops", "frames", "steps", "lives_lost")
_BOOL = {"True": True, "False": False}


@dataclass(frozen=True)
class Episode:
    """One row of ``episodes.csv``, typed."""

    episode: int
    seed: int
    status: str
    score: float | None
    noops: int | None
    frames: int | None
    steps: int | None
    lives_lost: int | None
    terminated: bool | None
    truncated: bool | None
    wall_seconds: float
    error: str
    spec_hash: str
    versions: str
    worker: str
    peak_rss_mb: float | None
    """The worker process's peak resident memory after this episode (MB); None if unknown."""
    end_reason: str = ""
    """Why the episode ended: one of :data:`pct_core.play.runner.END_REASONS`."""

    @property
    def ok(self) -> bool:
        return self.status == "ok"


def parse_row(row: dict[str, str]) -> Episode:
    """A CSV row as an :class:`Episode`; raises ValueError naming the bad field."""
    def number(name: str, kind: type, optional: bool) -> Any:
        text = row[name]
        if text == "" and optional:
            return None
        try:
            value = kind(text)
        except ValueError:
            raise ValueError(f"{name} is {text!r}, not a number") from None
        if not math.isfinite(value):  # nan and inf would make summary.json not JSON
            raise ValueError(f"{name} is {text!r}, not a finite number")
        return value

    def flag(name: str, optional: bool) -> bool | None:
        text = row[name]
        if text == "" and optional:
            return None
        if text not in _BOOL:
            raise ValueError(f"{name} is {text!r}, not True/False")
        return _BOOL[text]

    status = row["status"]
    if status not in ("ok", "error"):
        raise ValueError(f"status is {status!r}, not ok/error")
    loose = status == "error"
    terminated, truncated = flag("terminated", loose), flag("truncated", loose)
    reason = row.get("end_reason") or (ERROR if loose else end_reason(terminated, truncated))
    if reason not in END_REASONS:
        raise ValueError(f"end_reason is {reason!r}, not one of {'/'.join(END_REASONS)}")
    return Episode(
        episode=number("episode", int, False), seed=number("seed", int, False), status=status,
        score=number("score", float, loose),
        **{name: number(name, int, loose) for name in _INT_FIELDS},
        terminated=terminated, truncated=truncated,
        wall_seconds=number("wall_seconds", float, False), error=row["error"],
        spec_hash=row["spec_hash"], versions=row["versions"], worker=row["worker"],
        peak_rss_mb=number("peak_rss_mb", float, True), end_reason=reason)


def _describe_difference(recorded: dict[str, Any], current: dict[str, Any]) -> str:
    parts = []
    for key, value in current.items():
        if recorded.get(key) != value:
            parts.append(f"{key.replace('_', ' ')} {_shown(key, recorded.get(key))} here, "
                         f"{_shown(key, value)} now")
    return "; ".join(parts)


def _shown(key: str, value: Any) -> str:
    """A recorded identity value as the user gave it (no frame cap rather than None)."""
    if key == "max_frames" and value is None:
        return "none (no frame cap)"
    return repr(value)


@dataclass
class ResultsDir:
    """The files of one evaluation's results directory."""

    path: Path
    manifest: dict[str, Any]
    rows: list[Episode] = field(default_factory=list)
    """Every row in file order (an episode re-run after an error has two rows)."""
    lock: DirLock | None = None
    """Held from :meth:`open` to :meth:`close`; None for a directory opened to :meth:`read`."""

    @property
    def episodes_csv(self) -> Path:
        return self.path / EPISODES

    def latest(self) -> dict[int, Episode]:
        """The last row of each episode: its current result."""
        latest: dict[int, Episode] = {}
        for row in self.rows:
            latest[row.episode] = row
        return dict(sorted(latest.items()))

    def finished(self) -> set[int]:
        """Episodes with a successful result (skipped when resuming)."""
        return {index for index, row in self.latest().items() if row.ok}

    # -- opening ---------------------------------------------------------------------------
    @classmethod
    def read(cls, path: str | Path) -> ResultsDir:
        """Open an existing results directory read-only (for ``pct report``)."""
        path = Path(path)
        if not path.is_dir():
            what = ("is a file, not a results directory (pct report reads the directory pct "
                    "eval or pct bench wrote)" if path.exists() else "no such results directory")
            raise UsageError(f"{path}: {what}")
        manifest = _read_manifest(path)
        if manifest is None:
            raise UsageError(f"{path}: not a pct eval results directory (no {MANIFEST})")
        results = cls(path, manifest)
        results.rows = _read_rows(path / EPISODES, manifest, repair=False)
        return results

    @classmethod
    def open(cls, path: str | Path, plan: EvalPlan) -> ResultsDir:
        """Create ``path`` for ``plan`` or resume it; refuse a corrupt, foreign or busy directory.

        The lock is taken before anything in the directory is read or written: of
        two evaluations started at once on a new directory, one makes it and the
        other is refused as busy (or, once the first has finished, resumes it or
        is refused as another evaluation). The lock is held until :meth:`close`.
        """
        path = Path(path)
        if path.is_dir() and not (path / MANIFEST).exists() and _foreign_entries(path):
            raise _not_a_results_directory(path)  # refused before a .lock is put in it
        check_output_dir(path)
        lock = DirLock(path)
        try:
            _remove_stale_temporaries(path)
            manifest = _read_manifest(path)
            if manifest is None:
                if _foreign_entries(path):
                    raise _not_a_results_directory(path)
                manifest = {"format": FORMAT, **plan.identity(), "spec_name": plan.spec_name,
                            "spec_file": plan.spec_file, "game": plan.game,
                            "env_id": plan.env_id, "env_kwargs": plan.env_kwargs,
                            "created": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
                            "pctagent": __version__, "plan": plan.as_dict()}
                write_atomic(path / MANIFEST, json.dumps(manifest, indent=2) + "\n")
            else:
                check_same_evaluation(path, manifest, plan)
            results = cls(path, manifest, lock=lock)
            results.rows = _read_rows(path / EPISODES, manifest, repair=True)
        except BaseException:
            lock.release()
            raise
        return results

    def close(self) -> None:
        """Release the directory for other evaluations."""
        if self.lock is not None:
            self.lock.release()
            self.lock = None

    # -- writing ---------------------------------------------------------------------------
    def writer(self) -> RowWriter:
        return RowWriter(self.episodes_csv)


def check_same_evaluation(path: Path, manifest: dict[str, Any], plan: EvalPlan) -> None:
    """Raise a one-line UsageError unless ``manifest`` (of ``path``) records ``plan``'s evaluation."""
    recorded = {key: manifest.get(key, IDENTITY_DEFAULTS.get(key)) for key in plan.identity()}
    if recorded != plan.identity() and plan.is_earlier_hash(recorded.get("spec_hash")):
        recorded["spec_hash"] = plan.spec_hash  # an earlier release's hash of the same section
    if recorded != plan.identity():
        raise UsageError(f"--out {path}: holds another evaluation "
                         f"({_describe_difference(recorded, plan.identity())}); "
                         "use a new --out, or the spec and options it was made with")


def _not_a_results_directory(path: Path) -> UsageError:
    return UsageError(f"--out {path}: directory is not empty and has no {MANIFEST}, so it is "
                      "not a pct eval results directory; choose another --out")


def _is_ours(name: str) -> bool:
    """The lock, a writability probe or an unfinished atomic write: not a sign of foreign use."""
    return name == LOCK or name.startswith(PROBE_PREFIX) or (name.startswith(".")
                                                             and name.endswith(TEMP_SUFFIX))


def _foreign_entries(path: Path) -> list[str]:
    return [entry.name for entry in path.iterdir() if not _is_ours(entry.name)]


def _remove_stale_temporaries(path: Path) -> None:
    """Left by a writer killed mid-write; safe to remove while holding the lock."""
    for entry in path.iterdir():
        if entry.name != LOCK and _is_ours(entry.name):
            try:
                entry.unlink()
            except OSError:
                pass


_WHOLE = "a whole number >= 0"
_MANIFEST_KEYS: dict[str, tuple[str, Any]] = {
    "protocol": ("a string", lambda v: isinstance(v, str)),
    "spec_hash": ("a string", lambda v: isinstance(v, str)),
    "seed": (_WHOLE, lambda v: _is_whole(v, 0)),
    "noop_max": (_WHOLE, lambda v: _is_whole(v, 0)),
    "max_frames": ("a whole number >= 1 or null", lambda v: v is None or _is_whole(v, 1)),
}
"""The keys every run.json has (the evaluation's identity), with the type each must have."""
IDENTITY_DEFAULTS: dict[str, Any] = {"agent": "hierarchy"}
"""Identity keys a run.json made before they existed lacks, and the value it had then."""
_OPTIONAL_KEYS: dict[str, tuple[str, Any]] = {
    "agent": ("a string", lambda v: isinstance(v, str)),
    "spec_name": ("a string", lambda v: isinstance(v, str)),
    "spec_file": ("a string", lambda v: isinstance(v, str)),
    "game": ("a string", lambda v: isinstance(v, str)),
    "env_id": ("a string", lambda v: isinstance(v, str)),
    "env_kwargs": ("a mapping", lambda v: isinstance(v, dict)),
}
"""Descriptive keys: checked when present (an older run.json may lack some)."""


def _is_whole(value: Any, minimum: int) -> bool:
    return isinstance(value, int) and not isinstance(value, bool) and value >= minimum


MAX_RESULTS_BYTES = 256 * 1024 * 1024
"""The largest results file read (the episodes.csv of 100,000 episodes is about 30 MB): a
link to a device or a runaway file is refused, not read without end."""


def _read_results_file(file: Path) -> str | None:
    """The text of one of a run's own files (None if there is none): a regular file of at most
    :data:`MAX_RESULTS_BYTES`; a link to a device, a pipe or a link that loops is one line."""
    if not os.path.lexists(file):
        return None
    try:
        return read_text_file(file, kind="results file", limit=MAX_RESULTS_BYTES, pipes=False)
    except InputFileError as exc:
        raise UsageError(f"{file}: {exc}; this is not a usable results directory: fix or "
                         "remove the file") from None


def requested_episodes(path: Path) -> int | None:
    """How many episodes the last evaluation into ``path`` asked for (``summary.json``'s
    ``requested``); None when not known (no summary, written before 0.3, or damaged: the
    summary is derived from episodes.csv, so a damaged one is not an error here)."""
    try:
        text = _read_results_file(path / SUMMARY)
        value = parse_json(text)["requested"] if text is not None else None  # type: ignore[index]
    except (UsageError, ValueError, KeyError, TypeError):
        return None
    return value if _is_whole(value, 1) else None


def _read_manifest(path: Path) -> dict[str, Any] | None:
    file = path / MANIFEST
    text = _read_results_file(file)
    if text is None:
        return None
    try:
        manifest = parse_json(text)
    except ValueError as exc:
        raise UsageError(f"{file}: corrupt ({' '.join(str(exc).split())}); this is not a "
                         "usable results directory: choose another --out") from None
    if not isinstance(manifest, dict) or manifest.get("format") != FORMAT:
        raise UsageError(f"{file}: not a {FORMAT} manifest; this is not a pct eval results "
                         "directory: choose another --out")
    for key, (wanted, valid) in (*_MANIFEST_KEYS.items(), *_OPTIONAL_KEYS.items()):
        if key not in manifest and key in _OPTIONAL_KEYS:
            continue
        if key not in manifest:
            raise UsageError(f"{file}: corrupt: no key {key!r} ({wanted}); this is not a "
                             "usable results directory")
        if not valid(manifest[key]):
            shown = json.dumps(manifest[key])
            shown = shown if len(shown) <= 40 else shown[:37] + "..."
            raise UsageError(f"{file}: corrupt: key {key!r} is {shown}, not {wanted}; this is "
                             "not a usable results directory")
    return manifest


def _read_rows(file: Path, manifest: dict[str, Any], *, repair: bool) -> list[Episode]:
    text = _read_results_file(file)
    if text is None:
        return []
    if text and not text.endswith("\n"):
        # The last row was torn by a crash in the middle of a write: it never finished, drop it.
        text = text[:text.rfind("\n") + 1]
        if repair:
            with open(file, "r+", encoding="utf-8") as handle:
                handle.truncate(len(text.encode("utf-8")))
            print(f"pct eval: {file}: dropped a partly written last row", file=sys.stderr)
    reader = csv.DictReader(io.StringIO(text, newline=""))
    rows = []
    seed0 = manifest["seed"]
    legacy = bool(text) and tuple(reader.fieldnames or ()) == LEGACY_FIELDS
    try:
        if text and not legacy and tuple(reader.fieldnames or ()) != FIELDS:
            raise UsageError(f"{file}: corrupt: the header is not {','.join(FIELDS)}; fix or "
                             "remove the file, or choose another --out")
        for raw in reader:
            try:
                if None in raw or any(v is None for v in raw.values()):
                    raise ValueError("wrong number of fields")
                row = parse_row(raw)
                if row.seed != seed0 + row.episode:
                    raise ValueError(f"seed {row.seed} is not {seed0} + episode {row.episode}")
                if row.spec_hash != manifest["spec_hash"]:
                    raise ValueError(f"spec hash {row.spec_hash!r} is not this run's")
            except (ValueError, KeyError) as exc:
                raise UsageError(f"{file}:{reader.line_num}: corrupt row ({exc}); fix or "
                                 "remove the row, or choose another --out") from None
            rows.append(row)
    except csv.Error as exc:  # e.g. a field longer than the csv module reads
        line = reader.reader.line_num  # DictReader's own count is of the rows read whole
        raise UsageError(f"{file}:{line}: corrupt row ({exc}); fix or remove the "
                         "row, or choose another --out") from None
    if legacy and repair:
        _upgrade(file, rows)
    return rows


def _upgrade(file: Path, rows: list[Episode]) -> None:
    """Rewrite a file with the legacy header as the current one (its end reasons derived)."""
    out = io.StringIO()
    writer = csv.DictWriter(out, fieldnames=FIELDS, lineterminator="\n")
    writer.writeheader()
    for row in rows:
        writer.writerow({k: "" if v is None else v for k, v in asdict(row).items()})
    write_atomic(file, out.getvalue())


MAX_ERROR_CHARS = 2000
"""An error message is cut to this length, far below what the csv module can read back."""


class RowWriter:
    """Appends rows to ``episodes.csv``, each flushed and fsynced before the next."""

    def __init__(self, file: Path) -> None:
        new = not file.exists() or file.stat().st_size == 0
        self.handle = open(file, "a", encoding="utf-8", newline="")
        self.csv = csv.DictWriter(self.handle, fieldnames=FIELDS, lineterminator="\n")
        if new:
            self.csv.writeheader()
            self._sync()

    def write(self, row: dict[str, Any]) -> Episode:
        clean = {k: row.get(k, "") for k in FIELDS}
        error = " ".join(str(clean["error"]).split())
        if len(error) > MAX_ERROR_CHARS:
            error = error[:MAX_ERROR_CHARS - 3] + "..."
        clean["error"] = error
        self.csv.writerow(clean)
        self._sync()
        return parse_row({k: str(v) for k, v in clean.items()})

    def _sync(self) -> None:
        self.handle.flush()
        os.fsync(self.handle.fileno())

    def close(self) -> None:
        self.handle.close()

    def __enter__(self) -> RowWriter:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


class DirLock:
    """An exclusive ``flock`` on ``DIR/.lock`` that lives exactly as long as its holder.

    The kernel drops a flock when the last descriptor of the locked file is
    closed, and a process's descriptors are closed when it dies, also by
    SIGKILL: so a lock can never outlive its holder and block a resume. Forked
    children (the eval workers) would inherit the descriptor and keep the lock
    alive, so each child closes its copy right after the fork. The file holds
    the holder's process id and host, only to name it in the busy message.
    """

    def __init__(self, path: Path, *, option: str = "--out", holder: str = "pct eval") -> None:
        """Lock ``path`` (a directory) or raise a one-line :class:`UsageError` naming ``option``
        and saying that another ``holder`` has it."""
        self.handle = None
        try:
            import fcntl
        except ImportError:  # no advisory locks on this platform
            return
        try:
            handle = open(path / LOCK, "a+", encoding="utf-8")
        except OSError as exc:  # a directory or a read-only file in its place
            raise UsageError(f"{option} {path}: cannot open its lock file {path / LOCK}: "
                             f"{exc.strerror or exc}; remove it, or choose another "
                             f"{option}") from None
        try:
            fcntl.flock(handle.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            owner = _describe_owner(_holder_text(handle))
            handle.close()
            raise UsageError(f"{option} {path}: in use by another {holder}{owner}; wait for it "
                             f"to finish or choose another {option}") from None
        except OSError as exc:  # a file system without locks
            handle.close()
            raise UsageError(f"{option} {path}: cannot lock {path / LOCK}: "
                             f"{exc.strerror or exc}") from None
        handle.seek(0)
        handle.truncate()
        handle.write(f"{os.getpid()} {socket.gethostname()}\n")
        handle.flush()
        self.handle = handle
        if hasattr(os, "register_at_fork"):
            held = weakref.ref(self)
            os.register_at_fork(after_in_child=lambda: _drop_in_child(held))

    def release(self) -> None:
        if self.handle is not None:
            self.handle.close()  # closing drops the lock
            self.handle = None


def _drop_in_child(held: weakref.ref[DirLock]) -> None:
    """In a forked child: close the inherited descriptor (the parent keeps the lock)."""
    lock = held()
    if lock is not None and lock.handle is not None:
        try:
            lock.handle.close()
        except OSError:
            pass
        lock.handle = None


OWNER_WAIT_SECONDS = 0.5
"""How long a refused process waits for the holder, which takes the lock and then writes its
id, to have written it (so the busy message can name it)."""


def _holder_text(handle: Any) -> str:
    """The lock file's text once the holder has written it (empty if it has not in time)."""
    deadline = time.monotonic() + OWNER_WAIT_SECONDS
    while True:
        handle.seek(0)
        text = handle.read()
        if text.strip() or time.monotonic() >= deadline:
            return text
        time.sleep(0.01)


def _describe_owner(text: str) -> str:
    """`` (process N)`` or `` (process N on HOST)`` from the lock file's "pid host"."""
    parts = text.split()
    if not parts or not parts[0].isdigit():
        return ""
    if len(parts) > 1 and parts[1] != socket.gethostname():
        return f" (process {parts[0]} on {parts[1]})"
    return f" (process {parts[0]})"


write_atomic = write_output
"""The name this module's writer had before it moved to :mod:`pct_core.paths` (kept)."""
