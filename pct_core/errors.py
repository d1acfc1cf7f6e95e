"""The errors pctagent reports, each as one line: problems in user input and failures of a run.

Exit codes (see :mod:`pct_core.cli`): :class:`SpecError` and :class:`UsageError`
are bad input (2); :class:`EnvError` and :class:`EpisodeError` are failures of
the emulator, a plugin or an episode (1). A spec problem is reported as
``file:line: key: message``.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass

Path = tuple[str | int, ...]


def format_path(path: Path) -> str:
    """``("units", "distance", "limit", 1)`` -> ``units.distance.limit[1]``."""
    text = ""
    for part in path:
        if isinstance(part, int):
            text += f"[{part}]"
        else:
            text += f".{part}" if text else str(part)
    return text or "(top level)"


def allowed(values: Iterable[object]) -> str:
    """`` (allowed: a, b, c)`` for the end of a message; empty when there are none."""
    items = [str(v) for v in values]
    return f" (allowed: {', '.join(items)})" if items else " (allowed: none available)"


@dataclass(frozen=True)
class Problem:
    """One thing wrong with an input file, at a line and key."""

    file: str
    line: int | None
    path: Path
    message: str

    def __str__(self) -> str:
        where = f"{self.file}:{self.line}" if self.line else self.file
        return f"{where}: {format_path(self.path)}: {self.message}"


class SpecError(Exception):
    """A spec could not be loaded; carries every problem found, in file order."""

    def __init__(self, problems: Sequence[Problem]) -> None:
        self.problems = sorted(problems, key=lambda p: (p.line or 0, format_path(p.path)))
        super().__init__("\n".join(str(p) for p in self.problems))


class UsageError(Exception):
    """A one-line error in how a command was called or in its run-time inputs (exit code 2)."""


class EnvError(Exception):
    """The environment could not be created or stepped (one-line message)."""


class EpisodeError(EnvError):
    """An episode stopped because the emulator or the agent raised (one-line message)."""
