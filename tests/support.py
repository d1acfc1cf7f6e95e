"""Helpers every test module may import: the repository's paths and `pct` as a subprocess.

(They live here, not in conftest.py: a test directory with its own conftest.py would
shadow a ``from support import ...``.)
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
HIERARCHIES = ROOT / "hierarchies"


def pct_command() -> list[str]:
    """The installed `pct` console script of this interpreter's environment."""
    script = Path(sys.executable).with_name("pct")
    return [str(script)] if script.exists() else [sys.executable, "-m", "pct_core.cli"]


def run_pct(*args: str, env: dict[str, str] | None = None, cwd: Path | None = None,
            timeout: float = 120) -> subprocess.CompletedProcess[str]:
    """Run `pct ARGS...` as a real subprocess and capture its output."""
    full_env = {**os.environ, **(env or {})}
    return subprocess.run([*pct_command(), *args], capture_output=True, text=True,
                          env=full_env, cwd=cwd or ROOT, timeout=timeout)


ALE_BANNER = ("A.L.E: Arcade Learning Environment", "[Powered by Stella]")
"""The start of the lines ale-py itself may print on stderr (not pctagent's)."""


def one_line_error(result: subprocess.CompletedProcess[str], code: int = 2) -> str:
    """The single line ``pct`` printed on stderr for an error with exit ``code``."""
    assert result.returncode == code, (result.returncode, result.stdout, result.stderr)
    lines = [line for line in result.stderr.splitlines()
             if line.strip() and not line.startswith(ALE_BANNER)]
    assert len(lines) == 1, result.stderr
    assert "Traceback" not in result.stderr
    return lines[0]


class RamPlayer:
    """A scripted player for the emulator tests: it decides from the RAM (which only tests may
    read), through :meth:`choose`; it has the ``reset``/``act`` of an agent, so the episode loop
    plays it like one."""

    def __init__(self, env) -> None:
        self.ale = env.unwrapped.ale
        self.step = 0

    def reset(self, frame, seed=None) -> None:
        self.step = 0

    def act(self, frame) -> int:
        self.step += 1
        return self.choose(self.ale.getRAM())

    def choose(self, ram) -> int:
        raise NotImplementedError
