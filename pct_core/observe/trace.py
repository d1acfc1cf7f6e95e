"""Traces: one CSV row per agent step with every unit's signals (written and read here).

Columns, in this order (see docs/observing.md):

* ``step`` (1, 2, ... agent steps), ``frame`` (the emulator's episode frame
  number after the step), ``action`` (index), ``action_meaning`` (e.g.
  ``RIGHT``), ``reward`` (of this step), ``score`` (sum of rewards so far),
  ``lives``, ``pressed`` (the actuator's direction: +1 positive, -1 negative,
  0 neutral or launching);
* per unit, top-down (step order): ``L<level>.<unit>.reference``,
  ``.perception``, ``.error``, ``.output``, e.g. ``L1.distance.error``;
* per perception signal, in the plugin's declared order then ``press_rate``
  (and ``press_rate_<axis>`` for each axis of an actuator with ``axes``):
  ``signal.<name>``, e.g. ``signal.ball_x``.

Numbers are written with 6 significant digits.
"""

from __future__ import annotations

import csv
import io
import math
import re
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import IO, Any, Protocol

import numpy as np

from pct_core.binding.check import core_signals
from pct_core.errors import UsageError
from pct_core.paths import InputFileError, OutputError, read_text_file
from pct_core.play.agent import Agent

STEP_COLUMNS = ("step", "frame", "action", "action_meaning", "reward", "score", "lives", "pressed")
UNIT_QUANTITIES = ("reference", "perception", "error", "output")
SIGNAL_PREFIX = "signal."
UNIT_COLUMN = re.compile(r"^L(\d+)\.([A-Za-z_][A-Za-z0-9_]*)\.(reference|perception|error|output)$")



def _number(value: float) -> str:
    return "%.6g" % value


def unit_column(level: int, unit: str, quantity: str) -> str:
    """``unit_column(1, "distance", "error") == "L1.distance.error"``."""
    return f"L{level}.{unit}.{quantity}"


def trace_columns(agent: Agent) -> list[str]:
    """Every column a trace of ``agent`` has, in order."""
    hierarchy = agent.hierarchy
    columns = list(STEP_COLUMNS)
    for name in hierarchy.order:
        columns += [unit_column(hierarchy.levels[name], name, q) for q in UNIT_QUANTITIES]
    columns += [SIGNAL_PREFIX + name for name in signal_names(agent)]
    return columns


def signal_names(agent: Agent) -> list[str]:
    """The perception's declared signals, the look-aheads' (``lookahead:``), then the core ones
    (``press_rate``, ``press_rate_<axis>``)."""
    names = list(agent.checked.signals or agent.checked.provider.signals)
    names += [name for name in agent.checked.lookahead_signals if name not in names]
    return names + [name for name in core_signals(agent.checked.spec.actuator) if name not in names]


class ExtraColumns(Protocol):
    """More columns after the signals, e.g. a reorganisation's
    (:class:`~pct_core.observe.reorganising.ReorganisationColumns`)."""

    columns: list[str]

    def values(self) -> list[float]:
        """This step's values, one per column."""
        ...


class TraceWriter:
    """A run_episode observer that writes one CSV row per step to ``stream``.

    A row is one ``%`` format of a precomputed template (about 10 us for 50
    columns); a signal the perceiver did not return is written as an empty field.
    """

    def __init__(self, stream: IO[str], agent: Agent, action_meanings: Sequence[str],
                 name: str | None = None, extra: ExtraColumns | None = None) -> None:
        self._stream = stream
        self._name = name
        """The file ``stream`` writes, for errors (None: standard output)."""
        self._extra = extra
        """Columns after the signals (none by default)."""
        csv.writer(stream, lineterminator="\n").writerow(
            trace_columns(agent) + (list(extra.columns) if extra is not None else []))
        hierarchy = agent.hierarchy
        self._units = [hierarchy.units[name] for name in hierarchy.order]
        self._actuator = hierarchy.actuator
        self._signals = signal_names(agent)
        self._meanings = list(action_meanings)
        number_fields = (4 * len(self._units) + len(self._signals)
                         + (len(extra.columns) if extra is not None else 0))
        self._template = "%d,%d,%d,%s,%.6g,%.6g,%d,%d" + ",%.6g" * number_fields + "\n"
        self.score = 0.0
        self.rows = 0

    def __call__(self, step: int, frame: np.ndarray, action: int, reward: float,
                 info: dict[str, Any], agent: Agent) -> None:
        self.score += reward
        values: list[Any] = [step, info.get("episode_frame_number", step), action,
                             self._meanings[action], reward, self.score,
                             info.get("lives", 0), self._actuator.pressed]
        for unit in self._units:
            values += (unit.reference, unit.perception, unit.error, unit.output)
        signals = agent.signals
        more = self._extra.values() if self._extra is not None else []
        try:
            values += [signals[name] for name in self._signals]
            line = self._template % tuple(values + more)
        except (KeyError, TypeError):
            line = self._slow_row(values[:8 + 4 * len(self._units)], signals, more)
        try:
            self._stream.write(line)
        except BrokenPipeError:  # the reader has gone: the command ends quietly
            raise
        except OSError as exc:  # a full disk: the output's failure, not the episode's
            raise OutputError(exc.errno, exc.strerror, self._name) from None
        self.rows += 1

    def _slow_row(self, values: list[Any], signals: dict[str, float],
                  more: list[float]) -> str:
        fields = [str(v) for v in values[:4]] + [_number(v) for v in values[4:6]]
        fields += [str(int(v)) for v in values[6:8]] + [_number(v) for v in values[8:]]
        for name in self._signals:
            value = signals.get(name)
            fields.append("" if value is None else _number(value))
        fields += [_number(v) for v in more]
        return ",".join(fields) + "\n"


@dataclass
class Trace:
    """A trace read back: numeric columns as float arrays, ``action_meaning`` as strings."""

    path: str
    columns: dict[str, np.ndarray]
    action_meanings: list[str]
    levels: dict[int, list[str]] = field(default_factory=dict)
    """Level -> the units of that level, in column order."""

    @property
    def steps(self) -> np.ndarray:
        return self.columns["step"]

    def unit(self, level: int, unit: str, quantity: str) -> np.ndarray:
        return self.columns[unit_column(level, unit, quantity)]

    def __len__(self) -> int:
        return len(self.columns["step"])


def _float(text: str) -> float:
    try:
        return float(text)
    except ValueError:
        return math.nan


MAX_TRACE_BYTES = 1024 ** 3
"""The largest trace read (a 108,000-step trace of the shipped hierarchies is about 60 MB)."""


def read_trace(path: str | Path) -> Trace:
    """Read a trace CSV; raises :class:`UsageError` (one line) if it is not one."""
    name = str(path)
    try:
        text = read_text_file(path, kind="trace file", limit=MAX_TRACE_BYTES)
    except InputFileError as exc:
        raise UsageError(f"{name}: {exc}") from None
    try:
        reader = csv.reader(io.StringIO(text, newline=""))
        header = next(reader, None)
        rows = list(reader)
    except csv.Error as exc:
        raise UsageError(f"{name}: cannot read: {' '.join(str(exc).split())}") from None
    if not header:
        raise UsageError(f"{name}: empty file, not a trace (make one with 'pct trace')")
    missing = [c for c in ("step", "reward", "lives") if c not in header]
    levels: dict[int, list[str]] = {}
    for column in header:
        match = UNIT_COLUMN.match(column)
        if match and match.group(3) == "reference":
            levels.setdefault(int(match.group(1)), []).append(match.group(2))
    if missing or not levels:
        what = f"no {', '.join(missing)} column" if missing else "no L<level>.<unit>.* columns"
        raise UsageError(f"{name}: not a pct trace ({what}; make one with 'pct trace')")
    if not rows:
        raise UsageError(f"{name}: the trace has no rows")
    width = len(header)
    for number, row in enumerate(rows, start=2):
        if len(row) != width:
            raise UsageError(f"{name}:{number}: expected {width} fields, found {len(row)}")
    by_column = list(zip(*rows))
    columns: dict[str, np.ndarray] = {}
    meanings: list[str] = []
    for index, column in enumerate(header):
        if column == "action_meaning":
            meanings = list(by_column[index])
        else:
            columns[column] = np.array([_float(v) for v in by_column[index]], dtype=float)
    return Trace(name, columns, meanings, dict(sorted(levels.items())))
