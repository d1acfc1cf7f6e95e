"""``pct schema``: the JSON Schema of the YAML format, for editors."""

from __future__ import annotations

import argparse
import json

from pct_core.binding.docs import json_schema, markdown_reference
from pct_core.commands import summary


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("schema", help=summary("schema"),
                       description="Print the JSON Schema of hierarchy YAML files, generated from "
                       "the same models that validate them. Point your editor's YAML language "
                       "server at it for completion. --markdown prints docs/spec.md instead.")
    p.add_argument("--markdown", action="store_true", help="print the key reference as Markdown")
    p.set_defaults(handler=main)


def main(args: argparse.Namespace) -> int:
    if args.markdown:
        print(markdown_reference(), end="")
    else:
        print(json.dumps(json_schema(), indent=2))
    return 0
