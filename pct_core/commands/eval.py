"""``pct eval SPEC``: many episodes under a named protocol, recorded as they finish, resumable."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from pct_core.commands import summary
from pct_core.commands.options import (
    add_backend_arguments,
    backend_workers,
    check_seeds,
    directory_name,
    run_option,
    time_limits,
)
from pct_core.evaluation.agents import AGENT_KINDS, DEFAULT_AGENT, RANDOM
from pct_core.evaluation.backends import BACKENDS
from pct_core.evaluation.protocols import PROTOCOLS
from pct_core.evaluation.runner import evaluate, replay_command
from pct_core.evaluation.setup import default_out, plan_of
from pct_core.evaluation.store import EPISODES, HISTOGRAM, SUMMARY
from pct_core.play.runner import describe_end
from pct_core.plugins.registry import load_plugins


def add_parser(sub: argparse._SubParsersAction) -> None:
    protocols = "; ".join(f"{p.name}: {p.summary}" for p in PROTOCOLS.values())
    p = sub.add_parser(
        "eval", help=summary("eval"),
        description="Play N episodes of a hierarchy under an evaluation protocol, on local "
        "processes or a Ray cluster, and record each episode in DIR as it finishes "
        "(episodes.csv, summary.json, scores.png). Episode i plays seed S+i, so the scores do "
        "not depend on the number of workers or the backend, and `pct run DIR/spec.yaml --seed "
        "S+i` replays one episode alone. Running again into the same DIR resumes. Protocols: "
        f"{protocols}. See docs/protocols.md.")
    p.add_argument("spec", metavar="SPEC|GAME",
                   help="hierarchy YAML file; with --agent random also a game (Skiing) or an env "
                   "id (ALE/Skiing-v5): the random agent needs only the game")
    p.add_argument("--agent", choices=sorted(AGENT_KINDS), default=DEFAULT_AGENT,
                   help="what picks the actions: " + "; ".join(
                       f"{k.name}: {k.summary}" for k in AGENT_KINDS.values()))
    p.add_argument("--episodes", type=run_option("episodes"), metavar="N", required=True,
                   help="episodes to have in DIR (those already there are kept and skipped)")
    p.add_argument("--protocol", choices=sorted(PROTOCOLS), required=True,
                   help="the environment and start rules to evaluate under")
    p.add_argument("--seed", type=run_option("seed"), metavar="S",
                   help="seed of episode 0; episode i plays S+i (default: the spec's run.seed)")
    add_backend_arguments(p)
    p.add_argument("--out", type=directory_name, metavar="DIR",
                   help="results directory (default: pct-eval/<spec name>-<protocol>-seed<S>)")
    p.add_argument("--max-frames", type=run_option("max_frames"), metavar="F",
                   help="stop each episode after F emulator frames (for quick checks; default: "
                   "play to game over or the 108,000-frame cap)")
    p.add_argument("--force", action="store_true",
                   help="play the spec even if the protocol's frameskip is not the one it is "
                   "written for (its env's frameskip); without it such a run is refused and the "
                   "fitting spec named")
    p.add_argument("--no-plot", action="store_true",
                   help="do not draw the score histogram (scores.png)")
    p.set_defaults(handler=main)


def _format_env(plan) -> str:
    kwargs = plan.env_kwargs
    parts = [f"{k} {kwargs[k]}" for k in ("frameskip", "repeat_action_probability",
                                            "full_action_space") if k in kwargs]
    return plan.env_id + (f" ({', '.join(parts)})" if parts else "")


def format_speed(frames: int, seconds: float) -> str:
    """``speed: N emulator frames in T s = F frames/s`` for a summary line."""
    rate = f"{frames / seconds:,.0f}" if seconds > 0 else "-"
    return (f"speed: {frames:,} emulator frames in {seconds:.1f} s of wall time = {rate} "
            "frames/s (episodes played now, all workers)")


def main(args: argparse.Namespace) -> int:
    workers = backend_workers(args)
    registry = load_plugins()
    plan, prepared = plan_of(args.spec, args.agent, args.protocol, seed=args.seed,
                             max_frames=args.max_frames, force=args.force, registry=registry)
    out = Path(args.out) if args.out else default_out(plan)
    how = BACKENDS[args.backend].describe(workers, args.episodes)
    check_seeds(plan.seed, args.episodes)
    label = plan.spec_name if plan.agent != RANDOM else f"random agent ({plan.game})"
    print(f"{label}: protocol {plan.protocol}, {_format_env(plan)}, "
          + (f"{len(prepared[0].env_info.action_meanings)} actions, " if plan.agent != RANDOM
             else "")
          + (f"no-ops 0-{plan.noop_max}" if plan.noop_max else "no no-op starts")
          + (f", max {plan.max_frames} frames" if plan.max_frames else "")
          + f"; {args.episodes} episode(s), seeds {plan.seed}-{plan.seed + args.episodes - 1}, "
          f"on {how} -> {out}", flush=True)
    outcome = evaluate(plan, out, args.episodes, backend=args.backend, workers=workers,
                       address=args.address, plot=not args.no_plot, prepared=prepared,
                       limits=time_limits(args))
    s = outcome.summary
    if s["n"]:
        perfect = (f"  perfect {s['perfect_games']}/{s['n']}" if s["perfect_games"] is not None
                   else "")
        print(f"summary: {s['n']} episode(s)  mean {s['mean']:.2f}  std {s['std']:.2f}  "
              f"median {s['median']:g}  min {s['min']:g}  max {s['max']:g}  95% CI "
              f"[{s['ci95'][0]:.2f}, {s['ci95'][1]:.2f}]{perfect}", flush=True)
        ends = ", ".join(f"{describe_end(reason)} {count}"
                         for reason, count in s["end_reasons"].items() if count)
        print(f"ended by: {ends}", flush=True)
        if s["frozen"]:
            print(f"{s['frozen']} episode(s) froze (the emulator stopped playing the game): each "
                  "is scored as the screen showed it before the freeze; see the end_reason "
                  f"column of {outcome.results.path / EPISODES}", flush=True)
    if outcome.ran:
        print(format_speed(outcome.frames_played, outcome.play_seconds), flush=True)
    files = [EPISODES, SUMMARY] + ([HISTOGRAM] if outcome.histogram else [])
    print(f"results: {', '.join(str(outcome.results.path / f) for f in files)}")
    latest = [r for r in outcome.results.latest().values() if r.ok]
    if latest:
        best = max(latest, key=lambda r: (r.score, -r.episode))
        worst = min(latest, key=lambda r: (r.score, r.episode))
        print(f"replay one episode alone: "
              f"{replay_command(outcome.results.path, best.seed, plan)}  "
              f"(best: episode {best.episode}, score {best.score:g}; worst: episode "
              f"{worst.episode}, seed {worst.seed}, score {worst.score:g})")
    if outcome.failed:
        listed = ", ".join(str(r.episode) for r in outcome.failed[:10])
        more = "..." if len(outcome.failed) > 10 else ""
        print(f"pct eval: {len(outcome.failed)} episode(s) failed ({listed}{more}): see the "
              f"error column of {outcome.results.path / EPISODES}; run again to retry them",
              file=sys.stderr)
        return 1
    return 0
