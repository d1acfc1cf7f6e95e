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
    """``("units", "distance", "limit", 1)`` -> ``units.distance.limit[1]``.

    A key that is not a plain word (spaces, line breaks, unprintable or empty) is
    shown quoted, ``units.'my unit'``, so the path stays one unambiguous word.
    """
    text = ""
    for part in path:
        if isinstance(part, int) and not isinstance(part, bool):
            text += f"[{part}]"
            continue
        name = str(part)
        if not name or not name.isprintable() or any(c.isspace() or c == ":" for c in name):
            name = repr(name)
        text += f".{name}" if text else name
    return text or "(top level)"


def shown_path(text: object) -> str:
    """A path as an error message shows it: a name of thousands of characters is cut."""
    text = str(text)
    return text if len(text) <= 120 else f"{text[:60]}...{text[-40:]} ({len(text)} characters)"


def one_line(text: str) -> str:
    """``text`` with its line breaks (any of them, ``\\r`` and U+2028 too) turned into spaces."""
    return " ".join(part.strip() for part in text.splitlines() if part.strip())


def exception_line(exc: BaseException) -> str:
    """``Type: message`` of an exception raised by code we do not own (a plugin), on one line."""
    text = " ".join(str(exc).split())
    return f"{type(exc).__name__}: {text}" if text else type(exc).__name__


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
        file = shown_path(self.file)
        where = f"{file}:{self.line}" if self.line else file
        return f"{where}: {format_path(self.path)}: {one_line(self.message)}"


class SpecError(Exception):
    """A spec could not be loaded; carries every problem found, in file order."""

    def __init__(self, problems: Sequence[Problem]) -> None:
        self.problems = sorted(problems, key=lambda p: (p.line or 0, format_path(p.path)))
        super().__init__("\n".join(str(p) for p in self.problems))


class UsageError(Exception):
    """A one-line error in how a command was called or in its run-time inputs (exit code 2)."""


class EnvError(Exception):
    """The environment could not be created or stepped (one-line message)."""


class EnvIdError(EnvError):
    """The environment id is unknown, or not an ALE Atari game (a spec's ``env.id`` is wrong)."""


class PerceptionError(EnvError):
    """A perception plugin failed: building its perceiver, or a value it returned (one line)."""


class ControlError(EnvError):
    """A unit's numbers stopped being finite (a gain or a sum that overflows): one line naming
    the unit, so the episode ends as an error instead of playing on infinities or NaN."""


class EpisodeError(EnvError):
    """An episode stopped because the emulator or the agent raised (one-line message)."""


class EpisodeTimeoutError(EpisodeError):
    """An episode stopped because a step or the episode passed its time limit (one line)."""
