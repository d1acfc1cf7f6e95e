"""The ``pct`` command line: one sub-command module per verb under :mod:`pct_core.commands`.

Every user error ends as one line per problem on stderr and a non-zero exit
code, never a traceback: 2 for bad input (arguments, specs, missing files),
1 for failures while running (the emulator, a full disk), 130 when interrupted, 141 (quietly)
when the reader of standard output has gone.
"""

from __future__ import annotations

import argparse
import os
import sys
from collections.abc import Sequence

from pct_core.binding.env_pool import pooled_envs
from pct_core.commands import COMMANDS
from pct_core.errors import EnvError, SpecError, UsageError
from pct_core.paths import shown_path


class _Parser(argparse.ArgumentParser):
    """argparse with the one-line error style of the rest of the CLI."""

    def error(self, message: str) -> None:  # type: ignore[override]
        self.exit(2, f"{self.prog}: error: {message} (see '{self.prog} --help')\n")


class _Version(argparse.Action):
    """``--version``: the package metadata is read only when it is asked for."""

    def __call__(self, parser: argparse.ArgumentParser, *args: object) -> None:
        import pct_core

        print(f"pct (pctagent) {pct_core.__version__}")
        parser.exit(0)


def chosen_verb(argv: Sequence[str]) -> str | None:
    """The verb ``argv`` names (its first word that is not an option), if it is one of ours."""
    first = next((a for a in argv if not a.startswith("-")), None)
    return first if first in COMMANDS else None


def build_parser(verbs: Sequence[str] | None = None) -> argparse.ArgumentParser:
    """The ``pct`` parser with the full sub-parsers of ``verbs`` (default: all of them).

    The other verbs are listed with their one-line help only, so ``pct --help`` and ``pct
    VERB ...`` import no module but the one they run.
    """
    parser = _Parser(prog="pct", description="Perceptual Control Theory agents for Atari paddle "
                     "games: hierarchies written in YAML, played on the real emulator.")
    parser.add_argument("--version", action=_Version, nargs=0, help="show the version and exit")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    sub.required = True
    full = set(COMMANDS) if verbs is None else set(verbs)
    for command in COMMANDS.values():
        if command.name in full:
            command.load().add_parser(sub)
        else:
            sub.add_parser(command.name, help=command.help)
    return parser


MAX_PROBLEMS_SHOWN = 20
"""Problems of an input printed at most: a generated file with one mistake repeated 5,000 times
gave 5,000 lines; the first ones say what to fix."""


def main(argv: Sequence[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    if sys.stdout is None:  # started with standard output closed (`pct ... >&-`)
        if sys.stderr is not None:
            print("pct: error: standard output is closed; give the command somewhere to write",
                  file=sys.stderr)
        return 2
    verb = chosen_verb(argv)
    parser = build_parser([verb] if verb else [])
    args = parser.parse_args(argv)
    try:
        with pooled_envs():  # a ROM is loaded once for the environments of one game
            code = int(args.handler(args) or 0)
        sys.stdout.flush()  # a full disk under stdout fails here, not in Python's exit
        return code
    except SpecError as exc:
        for problem in exc.problems[:MAX_PROBLEMS_SHOWN]:
            print(problem, file=sys.stderr)
        more = len(exc.problems) - MAX_PROBLEMS_SHOWN
        if more > 0:
            print(f"{exc.problems[MAX_PROBLEMS_SHOWN].file}: {more} more problem(s) not shown; "
                  "fix these first", file=sys.stderr)
        return 2
    except UsageError as exc:
        print(f"pct {args.command}: error: {exc}", file=sys.stderr)
        return 2
    except EnvError as exc:  # the emulator or an episode failed while running
        print(f"pct {args.command}: error: {exc}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print(f"pct {args.command}: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        return quiet_broken_pipe()
    except OSError as exc:  # a full disk, a read-only folder, a device: one line, no traceback
        print(f"pct {args.command}: error: {describe_os_error(exc)}", file=sys.stderr)
        _silence_stdout()
        return 1


def describe_os_error(exc: OSError) -> str:
    """``PATH: No space left on device`` (standard output when the error names no file)."""
    where = shown_path(exc.filename) if exc.filename is not None else "standard output"
    return f"{where}: {exc.strerror or exc}"


def _silence_stdout() -> None:
    """Point stdout at /dev/null, so that Python's flush at exit cannot fail again on it."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        os.close(devnull)
    except (OSError, ValueError):  # stdout is not a real file: nothing will be flushed to it
        pass


SIGPIPE_EXIT = 128 + 13
"""What a shell reports for a program that SIGPIPE ended, as ``yes | head -1`` does."""


def quiet_broken_pipe() -> int:
    """End quietly when the reader of stdout has gone (``pct trace --out - | head -1``).

    Like Unix tools killed by SIGPIPE: no message, exit status 141. Standard output
    is pointed at /dev/null so that Python's flush at exit does not complain either.
    """
    _silence_stdout()
    return SIGPIPE_EXIT


if __name__ == "__main__":
    sys.exit(main())
