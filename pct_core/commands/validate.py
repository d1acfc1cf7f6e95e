"""``pct validate SPEC...``: check specs without running them."""

from __future__ import annotations

import argparse

from pct_core.binding.check import load_checked_spec
from pct_core.commands import summary
from pct_core.errors import SpecError
from pct_core.plugins.registry import load_plugins


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("validate", help=summary("validate"),
                       description="Check specs: YAML syntax, duplicate keys, unknown keys, types, "
                       "missing fields, plugin and signal names, environment id and actions, "
                       "wiring between units and cycles. Prints one line per problem as "
                       "FILE:LINE: KEY: MESSAGE and exits 2 if there is any.")
    p.add_argument("specs", nargs="+", metavar="SPEC", help="hierarchy YAML file(s)")
    p.set_defaults(handler=main)


def main(args: argparse.Namespace) -> int:
    registry = load_plugins()
    problems = []
    for path in args.specs:
        try:
            checked = load_checked_spec(path, registry)
        except SpecError as exc:
            problems.extend(exc.problems)
            continue
        levels = max(checked.levels.values())
        print(f"{path}: ok ({len(checked.order)} units in {levels} levels, perception "
              f"'{checked.provider.name}', {checked.spec.env.id})")
    if problems:
        raise SpecError(problems)
    return 0
