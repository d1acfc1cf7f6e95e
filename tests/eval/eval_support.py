"""Helpers for the `pct eval` tests: running evals, reading results, a plugin that crashes.

The crashing plugin is a real distribution installed (tests/distributions.py) into a temporary
directory put on PYTHONPATH, found by `pct` through its ``pctagent`` entry point
exactly like any third-party plugin. The first perceiver to claim a token file
(atomically, across processes) fails after a few steps, by raising or by
killing its own process, or by hanging (``hang``: a sleep the interpreter can
interrupt; ``deaf``: the same with the watchdog's signal blocked, as native code
that never returns would be); every other episode plays normally. So exactly one
episode of an evaluation crashes, whatever the number of workers.
"""

from __future__ import annotations

import csv
from pathlib import Path

from distributions import install_made, make_distribution
from support import HIERARCHIES, pct_inprocess, run_pct

BREAKOUT = HIERARCHIES / "breakout.yaml"
SHORT = ("--max-frames", "1200")
"""Episodes cut at 1200 emulator frames: a fifth of a second each."""

PLAYED = ("episode", "seed", "status", "score", "noops", "frames", "steps", "lives_lost",
          "terminated", "truncated")
"""The columns that must not depend on the backend or the number of workers."""


def pct_eval(spec: Path, out: Path, *args: str, env: dict[str, str] | None = None,
             protocol: str = "paper", episodes: int = 4, plot: bool = False,
             timeout: float = 180, process: bool = False):
    """`pct eval` of short episodes; without the histogram unless ``plot`` (it costs a second).

    It runs in this process, or with ``process`` as a subprocess: for a module shadowed on
    PYTHONPATH (only a new process imports it from there) or a Ray driver whose workers must
    find a plugin through PYTHONPATH.
    """
    runner = run_pct if process else pct_inprocess
    return runner("eval", str(spec), "--episodes", str(episodes), "--protocol", protocol,
                  "--out", str(out), *SHORT, *args, *(() if plot else ("--no-plot",)),
                  env=env, timeout=timeout)


def rows(out: Path) -> list[dict[str, str]]:
    with open(out / "episodes.csv", newline="", encoding="utf-8") as handle:
        return list(csv.DictReader(handle))


def played(out: Path) -> list[tuple[str, ...]]:
    """The played columns of every row, by episode."""
    return sorted((tuple(r[k] for k in PLAYED) for r in rows(out)), key=lambda r: int(r[0]))


def one_line_error(result) -> str:
    err = result.stderr.strip().splitlines()
    errors = [line for line in err if line.startswith("pct ")]
    assert len(errors) == 1, result.stderr
    assert "Traceback" not in result.stderr
    return errors[0]


CRASHY_MODULE = '''\
"""A perception that crashes one episode: the first perceiver to claim the token file."""
import os
import signal
import time

from pydantic import BaseModel, ConfigDict

from pct_core import PerceptionProvider, hookimpl


class Params(BaseModel):
    model_config = ConfigDict(extra="forbid")
    token: str
    mode: str = "raise"
    after: int = 30


class Perceiver:
    def __init__(self, params, env):
        self.p = params
        try:
            os.close(os.open(params.token, os.O_CREAT | os.O_EXCL | os.O_WRONLY))
            self.crasher = True
        except FileExistsError:
            self.crasher = False
        self.steps = 0

    def reset(self, frame):
        self.steps = 0

    def perceive(self, frame):
        self.steps += 1
        if self.crasher and self.steps > self.p.after:
            if self.p.mode == "kill":
                os.kill(os.getpid(), signal.SIGKILL)
            if self.p.mode == "deaf":
                signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGALRM})
            if self.p.mode in ("hang", "deaf"):
                try:
                    time.sleep(3600)
                except Exception:  # a plugin that swallows errors must still be stopped
                    pass
            raise RuntimeError("crashy perception failed on purpose")
        return {"x": 0.0}


@hookimpl
def pct_register_perceptions(register):
    register(PerceptionProvider(name="crashy", signals={"x": "always 0"}, factory=Perceiver,
                                params_model=Params))
'''

CRASHY_SPEC = """\
name: crashy
env: {{id: BreakoutNoFrameskip-v4}}
perception:
  plugin: crashy
  params: {{token: "{token}", mode: {mode}}}
units:
  hold:
    perception: x
    reference: 0
actuator: {{positive: RIGHT, negative: LEFT, launch: {{enabled: false}}}}
"""


def install_crashy(root: Path) -> Path:
    """Install the crashing plugin into ``root/site``; return that directory."""
    project = make_distribution(root, "pct-crashy", CRASHY_MODULE, version="0.0.1")
    return install_made(root / "site", project)


def crashy_spec(directory: Path, mode: str) -> tuple[Path, Path]:
    """A spec whose perception crashes one episode by ``mode``; returns (spec, token file)."""
    token = directory / f"token-{mode}"
    spec = directory / f"crashy-{mode}.yaml"
    spec.write_text(CRASHY_SPEC.format(token=token, mode=mode))
    return spec, token


def shadow_module(directory: Path, name: str) -> dict[str, str]:
    """A PYTHONPATH on which importing ``name`` fails, as if it were not installed."""
    package = directory / "shadow" / name
    package.mkdir(parents=True)
    (package / "__init__.py").write_text(f"raise ImportError('no module named {name} (test)')\n")
    return {"PYTHONPATH": str(directory / "shadow")}
