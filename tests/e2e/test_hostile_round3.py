"""Failures found by the hostile audit of issue 25 (round 3): one small test per failure.

Each test failed on the audited main (372b398) and passes since its fix (`pct report`'s
incomplete and empty runs are tested in tests/eval/test_report.py). They drive
the real `pct` on short real ALE episodes: in this process (a command that would hang runs
into the time limit of `pct_inprocess`, which ends the test process), as a subprocess where a
process-wide state is at stake (a closed standard output), the parser alone where that is
enough.
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from distributions import make_distribution, pip_install
from support import HIERARCHIES, one_line_error, pct_inprocess

from pct_core.cli import build_parser

PONG = HIERARCHIES / "pong.yaml"

HANG_GUARD = 60
"""Seconds a command that must answer at once is given before it counts as hung."""


# --- a results count no run can reach: the plan of 1e11 episodes eats gigabytes -------------

@pytest.mark.parametrize("command", [
    ["eval", str(PONG), "--protocol", "spec", "--episodes", "99999999999"],
    ["tune", str(PONG), "--protocol", "spec", "--episodes", "99999999999"],
    ["bench", "--protocol", "paper", "--episodes", "99999999999"],
])
def test_a_huge_episode_count_is_refused_like_pct_run_does(command: list[str]) -> None:
    """`pct run --episodes` stops at 100000; eval/tune/bench took 99999999999 and grew to
    3.4 GB resident in 25 s without playing one episode."""
    with pytest.raises(SystemExit) as stop:
        build_parser().parse_args(command)
    assert stop.value.code == 2


# --- a FIFO as an input file: read without end ------------------------------------------------

def test_validate_of_a_fifo_is_one_line_not_a_hang(tmp_path: Path) -> None:
    """`pct validate FIFO` (also run, trace, bench --manifest) blocked for ever on the open."""
    fifo = tmp_path / "spec.yaml"
    os.mkfifo(fifo)
    result = pct_inprocess("validate", str(fifo), timeout=HANG_GUARD)
    assert result.returncode == 2, result.stderr
    assert str(fifo) in result.stderr and "Traceback" not in result.stderr


def test_plot_of_a_fifo_is_one_line_not_a_hang(tmp_path: Path) -> None:
    fifo = tmp_path / "trace.csv"
    os.mkfifo(fifo)
    result = pct_inprocess("plot", str(fifo), "--out", str(tmp_path / "t.png"), timeout=HANG_GUARD)
    assert str(fifo) in one_line_error(result)


# --- record: a scale no canvas can have -------------------------------------------------------

def test_record_with_a_huge_scale_is_one_line(tmp_path: Path) -> None:
    """--scale 100000 ended in numpy's _ArrayMemoryError traceback (917 TiB canvas)."""
    result = pct_inprocess("record", str(PONG), "--max-frames", "50", "--scale", "100000",
                           "--out", str(tmp_path / "v.mp4"), timeout=HANG_GUARD)
    assert "--scale" in one_line_error(result)


# --- a full disk under a picture: the error names standard output, not the file --------------

def test_plot_to_a_full_disk_names_the_file(tmp_path: Path) -> None:
    trace = tmp_path / "t.csv"
    made = pct_inprocess("trace", str(PONG), "--max-frames", "60", "--out", str(trace))
    assert made.returncode == 0, made.stderr
    full = tmp_path / "full.png"
    full.symlink_to("/dev/full")
    result = pct_inprocess("plot", str(trace), "--out", str(full))
    error = [line for line in result.stderr.splitlines() if line.startswith("pct ")]
    assert result.returncode != 0 and "Traceback" not in result.stderr
    assert len(error) == 1 and "standard output" not in error[0] and str(full) in error[0], error


# --- eval --out '' writes into the current directory's default -------------------------------

def test_eval_out_empty_is_refused(tmp_path: Path) -> None:
    """explore refuses --out ''; eval silently wrote pct-eval/<spec>-... under the cwd."""
    result = pct_inprocess("eval", str(PONG), "--protocol", "spec", "--episodes", "1",
                           "--max-frames", "60", "--workers", "1", "--no-plot", "--out", "",
                           cwd=tmp_path)
    assert not (tmp_path / "pct-eval").exists()
    assert "--out" in one_line_error(result)


# --- a perception whose factory blocks: no time limit applies --------------------------------

SLOW_FACTORY = '''
import time
from pct_core import PerceptionProvider, hookimpl

class Perceiver:
    def __init__(self, params, env):
        time.sleep(3600)
    def reset(self, frame):
        pass
    def perceive(self, frame):
        return {"x": 0.0}

@hookimpl
def pct_register_perceptions(register):
    register(PerceptionProvider(name="slowfactory", signals={"x": "always 0"},
                                factory=Perceiver))
'''

SLOW_SPEC = """\
name: slowfactory
env: {id: BreakoutNoFrameskip-v4}
perception: {plugin: slowfactory}
units:
  hold: {perception: x, reference: 0}
actuator: {positive: RIGHT, negative: LEFT, launch: {enabled: false}}
"""


@pytest.fixture(scope="module")
def slow_factory(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, dict[str, str]]:
    root = tmp_path_factory.mktemp("slowfactory")
    site = pip_install(root / "site", make_distribution(root, "pct-slowfactory", SLOW_FACTORY,
                                                        version="0.0.1"))
    spec = root / "slow.yaml"
    spec.write_text(SLOW_SPEC)
    path = os.pathsep.join(p for p in (str(site), os.environ.get("PYTHONPATH", "")) if p)
    return spec, {"PYTHONPATH": path}


@pytest.mark.parametrize("backend", [None, "serial"])
def test_a_blocking_factory_ends_at_the_episode_time_limit(slow_factory, tmp_path: Path,
                                                           backend: str | None) -> None:
    """`pct run` and `pct eval --backend serial` hung past --episode-timeout 2 (the process
    backend does stop it): the perceiver's construction is outside the watchdog."""
    spec, env = slow_factory
    if backend is None:
        args = ["run", str(spec), "--episodes", "1", "--max-frames", "200"]
    else:
        args = ["eval", str(spec), "--protocol", "spec", "--episodes", "1", "--max-frames",
                "200", "--backend", backend, "--no-plot", "--out", str(tmp_path / "e")]
    result = pct_inprocess(*args, "--episode-timeout", "2", "--step-timeout", "2", env=env,
                           timeout=HANG_GUARD)
    assert "time limit" in result.stderr + result.stdout, result.stderr


# --- found by the re-audit after the fixes ----------------------------------------------------

@pytest.mark.parametrize("command", [
    ["tune", str(PONG), "--protocol", "paper", "--episodes", "1", "--trials", "99999999999"],
    ["tune", str(PONG), "--protocol", "paper", "--episodes", "1", "--study", ""],
    ["record", str(PONG), "--out", "x.mp4", "--fps", "99999999999"],
    ["record", str(PONG), "--out", "x.mp4", "--history", "999999999"],
    ["reorganise", str(PONG), "--protocol", "paper", "--episodes", "99999999999"],
    ["reorganise", str(PONG), "--protocol", "paper", "--episodes", "1", "--out", ""],
])
def test_unbounded_options_of_the_re_audit_are_refused(command: list[str]) -> None:
    with pytest.raises(SystemExit) as stop:
        build_parser().parse_args(command)
    assert stop.value.code == 2


def test_new_refuses_the_name_of_an_installed_plugin(tmp_path: Path, capsys) -> None:
    """`pct new pong` scaffolded a package that would shadow the built-in plugin."""
    from pct_core.cli import main

    assert main(["new", "pong", "--out", str(tmp_path / "p")]) == 2
    assert "NAME 'pong' is taken: perception 'pong' is provided by plugin 'pong'" in \
        capsys.readouterr().err
    assert not (tmp_path / "p").exists()


def test_a_closed_standard_output_is_one_line() -> None:
    import subprocess
    import sys

    code = ("import sys; sys.stdout = None; from pct_core.cli import main; "
            "sys.exit(main(['schema']))")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert done.returncode == 2 and "Traceback" not in done.stderr
    assert done.stderr.strip() == "pct: error: standard output is closed; give the command " \
        "somewhere to write"


SLEEPY_IMPORT = '''
import time
time.sleep(3600)
'''


def test_a_plugin_that_blocks_at_import_fails_alone(tmp_path: Path) -> None:
    """`pct plugins` and every command that loads the plugins hung on a plugin module that never
    finished importing; it is one FAILED line after the import time limit, the rest plays."""
    site = pip_install(tmp_path / "site", make_distribution(tmp_path, "pct-sleepyimport",
                                                            SLEEPY_IMPORT, version="0.0.1"))
    env = {"PYTHONPATH": str(site), "PCTAGENT_PLUGIN_IMPORT_SECONDS": "2"}
    listed = pct_inprocess("plugins", env=env, timeout=HANG_GUARD)
    assert listed.returncode == 0, listed.stderr
    failed = [line for line in (listed.stdout + listed.stderr).splitlines() if "FAILED" in line]
    assert len(failed) == 1 and "importing it took longer than its time limit of 2 s" in failed[0]
    assert "PCTAGENT_PLUGIN_IMPORT_SECONDS" in failed[0]
    validated = pct_inprocess("validate", str(PONG), env=env, timeout=HANG_GUARD)
    assert validated.returncode == 0, validated.stderr
