"""Argument types shared by sub-commands, with messages that name the bad value."""

from __future__ import annotations

import argparse
import math
import os
from collections.abc import Callable

from pct_core.errors import UsageError
from pct_core.evaluation.backends import BACKENDS, DEFAULT_BACKEND
from pct_core.limits import (
    DEFAULT_EPISODE_SECONDS,
    DEFAULT_STEP_SECONDS,
    EPISODE_OPTION,
    STEP_OPTION,
    TimeLimits,
)
from pct_core.play.runner import EpisodeSettings
from pct_core.spec.model import MAX_SEED, RunSpec


def _whole_number_in(text: str, minimum: int, maximum: int | None = None) -> int:
    try:
        value = int(text)
    except ValueError:
        value = None
    if value is None or value < minimum or (maximum is not None and value > maximum):
        shown = repr(text) if value is None else value
        wanted = (f">= {minimum}" if maximum is None else f"from {minimum} to {maximum}")
        raise argparse.ArgumentTypeError(f"expected a whole number {wanted}, got {shown}")
    return value


def positive_int(text: str) -> int:
    """An argparse type: a whole number >= 1."""
    return _whole_number_in(text, 1)


def whole_number(minimum: int, maximum: int | None = None) -> Callable[[str], int]:
    """An argparse type: a whole number from ``minimum`` to ``maximum`` (None: no maximum)."""
    def parse(text: str) -> int:
        return _whole_number_in(text, minimum, maximum)
    parse.__name__ = "whole number"
    return parse


def short_text(maximum: int) -> Callable[[str], str]:
    """An argparse type: a text of at most ``maximum`` characters (a title, a label).

    Why: matplotlib lays a title out glyph by glyph, so 100,000 characters took 41 s to draw
    a picture nobody can read; a bound answers at once.
    """
    def parse(text: str) -> str:
        if len(text) > maximum:
            raise argparse.ArgumentTypeError(f"at most {maximum} characters, got {len(text)}")
        return text
    parse.__name__ = "text"
    return parse


def check_seeds(seed: int, episodes: int) -> None:
    """UsageError if episode ``episodes - 1`` would play a seed past the largest one.

    Why: episode i plays seed + i, and ``pct run --seed S+i`` replays it alone, which needs
    S+i to be a seed ``--seed`` accepts; ``--seed 4294967295 --episodes 2`` played 2**32.
    """
    last = seed + episodes - 1
    if last > MAX_SEED:
        raise UsageError(f"--seed {seed} with {episodes} episodes: the last would play seed "
                         f"{last}, past the largest seed {MAX_SEED}; choose --seed "
                         f"{MAX_SEED - episodes + 1} or less")


def run_field_bounds(name: str) -> tuple[int, int | None]:
    """The (minimum, maximum or None) the spec allows for ``run.<name>``, read from the model."""
    low, high = 0, None
    for rule in RunSpec.model_fields[name].metadata:
        if getattr(rule, "ge", None) is not None:
            low = rule.ge
        if getattr(rule, "gt", None) is not None:
            low = rule.gt + 1
        if getattr(rule, "le", None) is not None:
            high = rule.le
        if getattr(rule, "lt", None) is not None:
            high = rule.lt - 1
    return low, high


def run_option(name: str) -> Callable[[str], int]:
    """An argparse type for the option that overrides ``run.<name>``: the spec's own bounds.

    So ``--noop-max 100000000`` is refused just as ``run: {noop_max: 100000000}`` is.
    """
    low, high = run_field_bounds(name)

    def parse(text: str) -> int:
        return _whole_number_in(text, low, high)
    parse.__name__ = name
    return parse


def add_episode_arguments(parser: argparse.ArgumentParser, *, several: bool = False) -> None:
    """SPEC, --seed, --max-frames and --noop-max: what every command that plays episodes takes."""
    parser.add_argument("spec", metavar="SPEC", help="hierarchy YAML file")
    seed_help = ("seed of the first episode; episode i uses S+i" if several
                 else "seed of the episode")
    parser.add_argument("--seed", type=run_option("seed"), metavar="S",
                        help=f"{seed_help} (default: the spec's run.seed)")
    parser.add_argument("--max-frames", type=run_option("max_frames"), metavar="F",
                        help="stop each episode after F emulator frames (default: run.max_frames)")
    parser.add_argument("--noop-max", type=run_option("noop_max"), metavar="K",
                        help="up to K random no-op steps at each start (default: run.noop_max)")


def episode_settings(run: RunSpec, args: argparse.Namespace) -> EpisodeSettings:
    """The episode options of :func:`add_episode_arguments`, else the spec's ``run`` defaults."""
    return EpisodeSettings.resolve(run, args.seed, args.max_frames, args.noop_max)


def add_backend_arguments(parser: argparse.ArgumentParser) -> None:
    """--workers, --backend and --address: where `pct eval` and `pct tune` play episodes."""
    parser.add_argument("--workers", type=positive_int, metavar="W",
                        help="episodes played at once (default: the local cores for process; "
                        "the cluster's CPUs for ray)")
    parser.add_argument("--backend", choices=sorted(BACKENDS), default=DEFAULT_BACKEND,
                        help="; ".join(f"{b.name}: {b.summary}" for b in BACKENDS.values()))
    parser.add_argument("--address", metavar="ADDR",
                        help="Ray cluster address for --backend ray (default: RAY_ADDRESS, "
                        "else a local Ray)")
    add_time_limit_arguments(parser)


def backend_workers(args: argparse.Namespace) -> int | None:
    """Check the options of :func:`add_backend_arguments`; the workers (None: Ray decides)."""
    if args.address and args.backend != "ray":
        raise UsageError("--address is for --backend ray")
    if args.backend == "serial" and args.workers not in (None, 1):
        raise UsageError("--backend serial plays in this process: --workers must be 1")
    if args.backend == "process" and args.workers is None:
        return os.cpu_count() or 1
    return args.workers


def seconds_option(option: str) -> Callable[[str], float | None]:
    """An argparse type for a time limit in seconds: a positive number, or 0 for no limit."""
    def parse(text: str) -> float | None:
        try:
            value = float(text)
        except ValueError:
            value = math.nan
        if not math.isfinite(value) or value < 0 or value > MAX_LIMIT_SECONDS:
            raise argparse.ArgumentTypeError(
                f"{text!r} is not a number of seconds from 0 (no limit) to {MAX_LIMIT_SECONDS:g}")
        return value or None
    parse.__name__ = option
    return parse


MAX_LIMIT_SECONDS = 7 * 24 * 3600.0


def add_time_limit_arguments(parser: argparse.ArgumentParser) -> None:
    """--step-timeout and --episode-timeout: when a hung step or episode is given up."""
    parser.add_argument(STEP_OPTION, type=seconds_option(STEP_OPTION), metavar="SECONDS",
                        default=DEFAULT_STEP_SECONDS,
                        help="end an episode as 'timeout' when one step takes longer "
                        f"(default {DEFAULT_STEP_SECONDS:g}; 0: no limit)")
    parser.add_argument(EPISODE_OPTION, type=seconds_option(EPISODE_OPTION), metavar="SECONDS",
                        default=DEFAULT_EPISODE_SECONDS,
                        help="end an episode as 'timeout' when it takes longer "
                        f"(default {DEFAULT_EPISODE_SECONDS:g}; 0: no limit)")


def time_limits(args: argparse.Namespace) -> TimeLimits:
    """The limits of :func:`add_time_limit_arguments`."""
    return TimeLimits(args.step_timeout, args.episode_timeout)


def directory_name(text: str) -> str:
    """An argparse type for ``--out DIR``: a name, not ``''`` (which would write into the
    current directory)."""
    if not text.strip():
        raise argparse.ArgumentTypeError(f"{text!r}: give a directory name (an empty one would "
                                         "write into the current directory)")
    return text
