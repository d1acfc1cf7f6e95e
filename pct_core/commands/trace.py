"""``pct trace SPEC --out trace.csv``: one CSV row per step with every unit's signals."""

from __future__ import annotations

import argparse
import sys

from pct_core.commands import summary
from pct_core.commands.options import add_episode_arguments, episode_settings
from pct_core.errors import UsageError
from pct_core.observe import session
from pct_core.observe.trace import TraceWriter
from pct_core.paths import check_output_file, naming, open_output


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("trace", help=summary("trace"),
                       description="Play one episode and write one CSV row per agent step: step, "
                       "frame, action (index and meaning), reward, score, lives, the actuator's "
                       "press direction, each unit's reference, perception, error and output "
                       "(columns L<level>.<unit>.<quantity>) and every perception signal "
                       "(signal.<name>). 'pct plot' draws it. See docs/observing.md.")
    add_episode_arguments(p)
    p.add_argument("--out", required=True, metavar="FILE",
                   help="the CSV file to write ('-' for standard output)")
    p.add_argument("--force", action="store_true",
                   help="replace the --out file if it exists (without it, an existing file is kept)")
    p.set_defaults(handler=main)


def main(args: argparse.Namespace) -> int:
    to_stdout = args.out == "-"
    out = None if to_stdout else check_output_file(args.out, replace=args.force)
    checked, agent = session.load(args.spec)
    settings = episode_settings(checked.spec.run, args)
    try:
        stream = sys.stdout if out is None else open_output(out, "w", newline="",
                                                                encoding="utf-8")
    except OSError as exc:
        raise UsageError(f"--out {args.out}: cannot write: {exc.strerror}") from None
    try:
        writer = TraceWriter(stream, agent, checked.env_info.action_meanings,
                             None if out is None else args.out)
        result = session.play(checked, agent, settings, writer)
    finally:
        if out is not None:
            with naming(args.out):  # the last rows reach the disk here
                stream.close()
    print(f"{checked.spec.name}: {result.steps} steps (seed {result.seed}, score "
          f"{result.score:g}, frames {result.frames}) -> {args.out} ({writer.rows} rows)",
          file=sys.stderr if to_stdout else sys.stdout)
    return 0
