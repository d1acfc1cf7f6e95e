"""The study storage under misuse (issue 25, item 10): damaged, shared, raced. In-process."""

from __future__ import annotations

import sqlite3
from pathlib import Path

import pytest
from support import HIERARCHIES

from pct_core.cli import main
from pct_core.evaluation.store import DirLock
from pct_core.tuning import optuna_study
from pct_core.tuning.study import TuneSettings, Tuner, finished_trials

pytest.importorskip("optuna", reason="pct tune needs optuna (pip install 'pctagent[tune]')")

KABOOM = str(HIERARCHIES / "kaboom-objects.yaml")
QUICK = ["--protocol", "spec", "--episodes", "1", "--max-frames", "40", "--no-bar",
         "--backend", "serial", "--param", "units.position.gain=0.1:0.3"]
"""A trial of one 40-frame episode, played in this process (the storage is the point here)."""


def _tune(out: Path, *more: str) -> int:
    return main(["tune", KABOOM, *QUICK, "--out", str(out), *more])


def test_a_study_without_its_trials_table_is_one_line(tmp_path, capsys):
    """It gave `sqlite3.IntegrityError` (Optuna re-creates the table; the old rows collide)."""
    out = tmp_path / "t"
    assert _tune(out, "--trials", "1") == 0
    with sqlite3.connect(out / "study.db") as db:
        db.execute("PRAGMA foreign_keys=OFF")
        db.execute("DROP TABLE trials")
    capsys.readouterr()
    assert _tune(out, "--trials", "2") == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1, err
    assert err[0].startswith(f"pct tune: error: --study sqlite:///{(out / 'study.db').resolve()}"
                             ": the study storage is damaged or not a study (")


def test_a_study_in_use_by_another_tune_says_so(tmp_path, capsys):
    """Two tunes on one new storage raced in Optuna's schema creation; now the second waits
    for nothing and says "in use"."""
    out = tmp_path / "t"
    out.mkdir()
    held = DirLock(out, option="--study", holder="pct tune")
    try:
        assert _tune(out, "--trials", "1") == 2
    finally:
        held.release()
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and f"--study {out}: in use by another pct tune" in err[0], err
    assert not (out / "study.db").exists()


def test_a_shared_study_plays_exactly_its_trials(tmp_path):
    """A shared TPE study asked for 6 trials ran 7: a trial under way elsewhere now counts."""
    out = tmp_path / "t"
    settings = TuneSettings(spec=KABOOM, protocol="spec", episodes=1, trials=2, method="tpe",
                            max_frames=40, out=out, params=("units.position.gain=0.1:0.3",))
    tuner = Tuner(settings)
    url = optuna_study.storage_url(None, out)
    study = optuna_study.open_study(url, tuner.study_name, None)
    elsewhere = study.ask(optuna_study.distributions(tuner.params))  # another run's trial
    for key, value in optuna_study.owner_attrs().items():  # its owner is alive (this process)
        elsewhere.set_user_attr(key, value)
    outcome = tuner.run(bar=False)
    assert outcome.ran == 1
    assert len(finished_trials(study)) == 1 and len(study.trials) == 2
