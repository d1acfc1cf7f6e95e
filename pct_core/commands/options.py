"""Argument types shared by sub-commands, with messages that name the bad value."""

from __future__ import annotations

import argparse

from pct_core.play.runner import EpisodeSettings
from pct_core.spec.model import RunSpec


def _whole_number_at_least(text: str, minimum: int) -> int:
    try:
        value = int(text)
    except ValueError:
        value = None
    if value is None or value < minimum:
        shown = repr(text) if value is None else value
        raise argparse.ArgumentTypeError(f"expected a whole number >= {minimum}, got {shown}")
    return value


def positive_int(text: str) -> int:
    """An argparse type: a whole number >= 1."""
    return _whole_number_at_least(text, 1)


def non_negative_int(text: str) -> int:
    """An argparse type: a whole number >= 0."""
    return _whole_number_at_least(text, 0)


def add_episode_arguments(parser: argparse.ArgumentParser, *, several: bool = False) -> None:
    """SPEC, --seed, --max-frames and --noop-max: what every command that plays episodes takes."""
    parser.add_argument("spec", metavar="SPEC", help="hierarchy YAML file")
    seed_help = ("seed of the first episode; episode i uses S+i" if several
                 else "seed of the episode")
    parser.add_argument("--seed", type=non_negative_int, metavar="S",
                        help=f"{seed_help} (default: the spec's run.seed)")
    parser.add_argument("--max-frames", type=positive_int, metavar="F",
                        help="stop each episode after F emulator frames (default: run.max_frames)")
    parser.add_argument("--noop-max", type=non_negative_int, metavar="K",
                        help="up to K random no-op steps at each start (default: run.noop_max)")


def episode_settings(run: RunSpec, args: argparse.Namespace) -> EpisodeSettings:
    """The episode options of :func:`add_episode_arguments`, else the spec's ``run`` defaults."""
    return EpisodeSettings.resolve(run, args.seed, args.max_frames, args.noop_max)
