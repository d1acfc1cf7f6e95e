"""Sub-commands of ``pct``: one module per verb, each with ``add_parser(subparsers)``.

:data:`COMMANDS` names every verb, its module and its one-line help, so ``pct --help`` lists the
verbs without importing any of them, and ``pct VERB`` imports only its own module (the emulator,
pydantic and numpy load only for the verbs that need them).
"""

from __future__ import annotations

import importlib
from dataclasses import dataclass
from types import ModuleType


@dataclass(frozen=True)
class Command:
    """A verb of ``pct``: where it lives and what it does, in one line."""

    name: str
    module: str
    help: str

    def load(self) -> ModuleType:
        """The verb's module (it has ``add_parser(subparsers)``)."""
        return importlib.import_module(self.module)


COMMANDS: dict[str, Command] = {c.name: c for c in (
    Command("run", "pct_core.commands.run",
            'play episodes of a hierarchy and report the scores'),
    Command("validate", "pct_core.commands.validate",
            'check hierarchy YAML files without running them'),
    Command("schema", "pct_core.commands.schema",
            'print the JSON Schema (or Markdown reference) of the format'),
    Command("plugins", "pct_core.commands.plugins_cmd",
            'list perception plugins and the signals they provide'),
    Command("eval", "pct_core.commands.eval",
            'evaluate a hierarchy over many episodes under a protocol'),
    Command("bench", "pct_core.commands.bench",
            'play every game of the benchmark under a protocol and write the table'),
    Command("report", "pct_core.commands.report",
            'compare eval results with published agents (Markdown)'),
    Command("record", "pct_core.commands.record",
            'record a video of an episode with overlays and signals'),
    Command("trace", "pct_core.commands.trace",
            "write every unit's signals, step by step, to a CSV file"),
    Command("plot", "pct_core.commands.plot",
            'plot a trace: reference and perception per level'),
    Command("draw", "pct_core.commands.draw",
            'draw the hierarchy: units, perceptions, gains, wiring'),
    Command("tune", "pct_core.commands.tune",
            "tune a hierarchy's numeric parameters for the best mean score"),
    Command("reorganise", "pct_core.commands.reorganise",
            'play episodes while the hierarchy reorganises from its own error'),
    Command("explore", "pct_core.commands.explore",
            'explore a new game: colours, objects, the player and how it responds; suggests a YAML'),
    Command("new", "pct_core.commands.new",
            'scaffold a perception plugin distribution (for games that need Python)'),
)}
"""Every verb, in the order ``pct --help`` lists them."""


def summary(name: str) -> str:
    """The one-line help of verb ``name`` (what its parser and ``pct --help`` show)."""
    return COMMANDS[name].help
