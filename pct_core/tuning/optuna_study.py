"""Optuna, as `pct tune` uses it: the study storage and the samplers (imported late).

Every method, e-coli included, keeps its trials in an Optuna study, so there is
one storage story: SQLite in a directory by default, or any database URL
Optuna accepts (several machines can then share a study).
"""

from __future__ import annotations

import os
import socket
import warnings
from collections.abc import Callable
from pathlib import Path
from typing import Any

from pct_core.errors import UsageError
from pct_core.paths import pid_alive
from pct_core.tuning.params import TunableParam

OPTUNA_MISSING = ("pct tune needs Optuna, which is not installed here; install it with "
                  "pip install 'pctagent[tune]'")
STUDY_FILE = "study.db"


def import_optuna() -> Any:
    try:
        import optuna
    except ImportError:
        raise UsageError(OPTUNA_MISSING) from None
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    return optuna


def storage_directory(study: str | None, out: Path) -> Path | None:
    """The directory of a ``study.db`` storage (None for a database URL)."""
    if study and "://" in study:
        return None
    return Path(study) if study else out


def storage_url(study: str | None, out: Path) -> str:
    """``--study``: a database URL as given, else a directory holding ``study.db``."""
    directory = storage_directory(study, out)
    if directory is None:
        return str(study)
    directory.mkdir(parents=True, exist_ok=True)
    return f"sqlite:///{(directory / STUDY_FILE).resolve()}"


def storage_errors() -> tuple[type[BaseException], ...]:
    """The exceptions a damaged or foreign storage raises (SQLAlchemy's, sqlite3's, Optuna's
    storage errors): ``pct tune`` turns them into one line."""
    import sqlite3

    found: list[type[BaseException]] = [sqlite3.Error]
    try:
        import sqlalchemy.exc

        found.append(sqlalchemy.exc.SQLAlchemyError)
    except ImportError:
        pass
    optuna = import_optuna()
    found.append(optuna.exceptions.StorageInternalError)
    return tuple(found)


def damaged(url: str, exc: BaseException) -> UsageError:
    """The one-line error for a storage that failed (the database's own words, shortened)."""
    cause = getattr(exc, "orig", None) or exc  # SQLAlchemy wraps the driver's error
    text = " ".join(str(cause).split("[SQL:")[0].split())[:160]
    return UsageError(f"--study {url}: the study storage is damaged or not a study ({text}); "
                      "use a new --study (or repair the database)")


def distributions(params: list[TunableParam]) -> dict[str, Any]:
    optuna = import_optuna()
    made: dict[str, Any] = {}
    for p in params:
        if p.integer:
            made[p.name] = optuna.distributions.IntDistribution(
                int(round(p.low)), int(round(p.high)), log=p.log)
        else:
            made[p.name] = optuna.distributions.FloatDistribution(p.low, p.high, log=p.log)
    return made


def _tpe(seed: int, params: list[TunableParam]) -> Any:
    return import_optuna().samplers.TPESampler(seed=seed)


def _cmaes(seed: int, params: list[TunableParam]) -> Any:
    optuna = import_optuna()
    try:
        import cmaes  # noqa: F401  (Optuna's CMA-ES sampler is built on it)
    except ImportError:
        raise UsageError("--method cmaes needs the cmaes package; install it with "
                         "pip install 'pctagent[tune]'") from None
    x0 = {p.name: min(p.high, max(p.low, p.start)) for p in params}
    # Optuna 4.9 deprecated x0 (removal planned for 6.0, hence the pin in pyproject.toml) with
    # no replacement that starts the search at a given point; starting at the spec's values is
    # what this method promises, so the notice is silenced here, for this call only.
    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", message=".*`x0` has been deprecated",
                                category=FutureWarning)
        return optuna.samplers.CmaEsSampler(x0=x0, seed=seed)


def _ecoli(seed: int, params: list[TunableParam]) -> Any:
    # e-coli proposes its own points and adds them as finished trials; the study's sampler is
    # never asked, but a study needs one.
    return import_optuna().samplers.RandomSampler(seed=seed)


SAMPLERS: dict[str, Callable[[int, list[TunableParam]], Any]] = {
    "ecoli": _ecoli, "tpe": _tpe, "cmaes": _cmaes}
"""Method name -> the Optuna sampler of its study."""


def open_study(url: str, name: str, sampler: Any) -> Any:
    optuna = import_optuna()
    try:
        study = optuna.create_study(storage=url, study_name=name, sampler=sampler,
                                    direction="maximize", load_if_exists=True)
        study.trials  # read once: a damaged storage fails here
        return study
    except storage_errors() as exc:
        raise damaged(url, exc) from None
    except Exception as exc:  # a bad URL, an unreachable server, a missing driver
        text = " ".join(str(exc).split())
        raise UsageError(f"--study {url}: cannot open the study storage: {text}") from None


def owner_attrs() -> dict[str, Any]:
    """Who is evaluating a trial: so a later run can tell a dead owner's trial from a live one."""
    return {"host": socket.gethostname(), "pid": os.getpid()}


def fail_abandoned(study: Any) -> int:
    """Mark as failed the running trials whose process on this host is gone (a killed run)."""
    optuna = import_optuna()
    host = socket.gethostname()
    failed = 0
    for trial in study.get_trials(deepcopy=False, states=(optuna.trial.TrialState.RUNNING,)):
        attrs = trial.user_attrs
        if attrs.get("host") == host and isinstance(attrs.get("pid"), int) \
                and attrs["pid"] != os.getpid() and not pid_alive(attrs["pid"]):
            study.tell(trial.number, state=optuna.trial.TrialState.FAIL)
            failed += 1
    return failed
