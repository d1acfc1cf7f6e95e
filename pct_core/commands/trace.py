"""``pct trace SPEC --out trace.csv``: one CSV row per step with every unit's signals."""

from __future__ import annotations

import argparse
import sys
from contextlib import nullcontext

from pct_core.binding.check import CheckedSpec
from pct_core.commands import summary
from pct_core.commands.options import add_episode_arguments, episode_settings
from pct_core.control.reorganise import Reorganiser
from pct_core.errors import UsageError
from pct_core.limits import sigterm_interrupts
from pct_core.observe import session
from pct_core.observe.reorganising import ReorganisationColumns
from pct_core.observe.trace import TraceWriter
from pct_core.paths import (
    check_output_file,
    is_regular_output,
    naming,
    open_output,
    staged_output,
)
from pct_core.play.agent import Agent
from pct_core.play.reorganise import observing, switch_units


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
    p.add_argument("--reorganising", action="store_true",
                   help="the hierarchy reorganises while it plays, as the spec's reorganisation: "
                   "says and as 'pct eval --agent reorganising' plays the episode of this seed; "
                   "adds the columns reorg.measure.<group> (each walk's running measure of its "
                   "error), reorg.measured (1 on the steps the gate opened) and reorg.<parameter> "
                   "(every reorganised value, e.g. reorg.distance.gain)")
    p.set_defaults(handler=main)


def reorganiser_of(checked: CheckedSpec, agent: Agent, seed: int) -> Reorganiser:
    """The spec's reorganisation on ``agent``'s hierarchy, its walk seeded as `pct eval
    --agent reorganising` seeds the episode of ``seed``; a one-line error without a section."""
    section = checked.spec.reorganisation
    if section is None:
        raise UsageError(f"{checked.file}: --reorganising needs a reorganisation: section (see "
                         "docs/reorganisation.md)")
    try:
        reorganiser = Reorganiser(section, agent.hierarchy, fixed=switch_units(checked))
    except ValueError as exc:
        raise UsageError(f"{checked.file}: reorganisation: {exc}") from None
    reorganiser.start_episode(seed)
    return reorganiser


def main(args: argparse.Namespace) -> int:
    to_stdout = args.out == "-"
    out = None if to_stdout else check_output_file(args.out, replace=args.force)
    checked, agent = session.load(args.spec)
    settings = episode_settings(checked.spec.run, args)
    reorganiser = reorganiser_of(checked, agent, settings.seed) if args.reorganising else None
    # A file is written as a temporary that becomes --out once the episode is over, so an
    # interrupted trace keeps the file it would replace; a pipe or a device gets the rows live.
    staged = (staged_output(out, replace=args.force) if out is not None
              and is_regular_output(out) else nullcontext(out))
    with sigterm_interrupts(), staged as target:  # SIGTERM, like Ctrl-C, keeps the old file
        try:
            stream = sys.stdout if target is None else open_output(target, "w", newline="",
                                                                       encoding="utf-8")
        except OSError as exc:
            raise UsageError(f"--out {args.out}: cannot write: {exc.strerror}") from None
        try:
            writer = TraceWriter(stream, agent, checked.env_info.action_meanings,
                                 None if out is None else args.out,
                                 ReorganisationColumns(reorganiser) if reorganiser else None)
            result = session.play(checked, agent, settings, writer if reorganiser is None else
                                  session.fan_out([observing(reorganiser), writer]))
        finally:
            if target is not None:
                with naming(args.out):  # the last rows reach the disk here
                    stream.close()
    print(f"{checked.spec.name}: {result.steps} steps (seed {result.seed}, score "
          f"{result.score:g}, frames {result.frames}) -> {args.out} ({writer.rows} rows)",
          file=sys.stderr if to_stdout else sys.stdout)
    return 0
