"""``pct run SPEC``: play real episodes and print their scores."""

from __future__ import annotations

import argparse
import os
import statistics
import sys

from pct_core.binding.check import load_checked_spec
from pct_core.binding.envs import make_env
from pct_core.commands import summary
from pct_core.commands.options import (
    add_episode_arguments,
    add_time_limit_arguments,
    check_seeds,
    episode_settings,
    run_option,
    time_limits,
)
from pct_core.errors import UsageError
from pct_core.limits import within_step_limit
from pct_core.play.agent import Agent
from pct_core.play.runner import EpisodeResult, describe_end, run_episode


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("run", help=summary("run"),
                       description="Play real ALE episodes with the agent a YAML spec describes. "
                       "Prints each episode's score, frames and wall time, then a summary. The "
                       "same spec and seed always give the same score.")
    add_episode_arguments(p, several=True)
    p.add_argument("--episodes", type=run_option("episodes"), metavar="N",
                   help="episodes to play (default: the spec's run.episodes)")
    p.add_argument("--render", action="store_true",
                   help="show the game in the ALE window (needs a display)")
    add_time_limit_arguments(p)
    p.set_defaults(handler=main)


def display_available() -> bool:
    """Whether a window can be opened (an X11 or Wayland display, or a desktop OS)."""
    if sys.platform in ("win32", "darwin"):
        return True
    return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))


def format_episode(index: int, result: EpisodeResult) -> str:
    end = describe_end(result.end_reason)
    if result.frozen:
        end += (f" at frame {result.frames}: the emulator stopped playing the game; the score is "
                f"the one on screen before it, the freeze's reward {result.freeze_reward:+g} "
                "is not counted")
    return (f"episode {index + 1}: seed {result.seed}  score {result.score:g}  "
            f"frames {result.frames}  lives lost {result.lives_lost}  "
            f"{result.wall_seconds:.2f} s  ({end})")


def format_summary(results: list[EpisodeResult]) -> str:
    scores = [r.score for r in results]
    frames = sum(r.frames for r in results)
    seconds = sum(r.wall_seconds for r in results)
    rate = frames / seconds if seconds > 0 else 0.0
    return (f"summary: {len(scores)} episode(s)  mean {statistics.fmean(scores):.2f}  "
            f"median {statistics.median(scores):g}  min {min(scores):g}  max {max(scores):g}  "
            f"frames {frames}  {seconds:.1f} s  ({rate:.0f} frames/s)")


def main(args: argparse.Namespace) -> int:
    render_mode = None
    if args.render:
        # Checked before the spec: loading it starts the emulator, whose banner goes to stderr.
        if not display_available():
            raise UsageError("--render needs a display, and none is available "
                             "(DISPLAY is not set); run without --render")
        render_mode = "human"
    checked = load_checked_spec(args.spec)
    episodes = args.episodes or checked.spec.run.episodes
    settings = episode_settings(checked.spec.run, args)
    seed = settings.seed
    check_seeds(seed, episodes)
    env = make_env(checked.spec.env, render_mode=render_mode)
    limits = time_limits(args)
    agent = within_step_limit(limits, "building the agent", lambda: Agent(checked))
    print(f"{checked.spec.name}: {checked.spec.env.id} with perception "
          f"'{checked.provider.name}', {episodes} episode(s) from seed {seed}", flush=True)
    results = []
    try:
        for index in range(episodes):
            result = run_episode(env, agent, seed + index, noop_max=settings.noop_max,
                                 max_frames=settings.max_frames, limits=limits)
            results.append(result)
            print(format_episode(index, result), flush=True)
    finally:
        env.close()
        if results and len(results) < episodes:
            print(format_summary(results), flush=True)
    print(format_summary(results), flush=True)
    return 0
