"""``pct reorganise SPEC``: play episodes while the hierarchy reorganises from its own error."""

from __future__ import annotations

import argparse
import shlex
import sys
from pathlib import Path

from pct_core.commands import summary
from pct_core.commands.options import (
    add_time_limit_arguments,
    check_seeds,
    directory_name,
    run_option,
    time_limits,
)
from pct_core.evaluation.fit import check_fit
from pct_core.evaluation.protocols import PROTOCOLS
from pct_core.paths import check_output_dir
from pct_core.reorganisation.best import best_row
from pct_core.reorganisation.session import (
    BEST_FILE,
    CSV_FILE,
    LEARNT_FILE,
    Reorganisation,
    ReorganiseSettings,
)
from pct_core.spec.load import load_spec


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "reorganise", help=summary("reorganise"),
        description="Play N episodes one after the other under a protocol while the units the "
        "spec's reorganisation: section names change their parameters by e-coli steps driven "
        "by their own error (no score, reward or life signal), carrying the learnt values "
        "from one episode to the next. Writes DIR/reorganise.csv (a row per episode) and "
        "DIR/learnt.yaml (the spec with the values the last episode ended with, or with "
        "revert: after an episode it rejects, the best's, where the walk goes on from; the "
        "original is untouched) and DIR/best.yaml (the values of the episode of lowest "
        "intrinsic error), "
        "which pct eval plays. Running the same command again continues after the last finished "
        "episode. See docs/reorganisation.md.")
    p.add_argument("spec", metavar="SPEC", help="hierarchy YAML file with a reorganisation: "
                   "section")
    p.add_argument("--protocol", choices=sorted(PROTOCOLS), required=True,
                   help="the environment and start rules the episodes are played under")
    p.add_argument("--episodes", type=run_option("episodes"), metavar="N", required=True,
                   help="episodes in the run (those already in DIR count)")
    p.add_argument("--seed", type=run_option("seed"), metavar="S",
                   help="seed of episode 0; episode i plays S+i (default: the spec's run.seed)")
    p.add_argument("--walk-seed", type=run_option("seed"), metavar="K",
                   help="seed of the random directions (default: the spec's "
                   "reorganisation.seed)")
    p.add_argument("--out", type=directory_name, metavar="DIR",
                   help="output directory (default: pct-reorganise/<spec name>-<protocol>)")
    p.add_argument("--max-frames", type=run_option("max_frames"), metavar="F",
                   help="stop each episode after F emulator frames (for quick checks)")
    p.add_argument("--force", action="store_true",
                   help="play the spec even if the protocol's frameskip is not one it is "
                   "written for (as pct eval --force)")
    add_time_limit_arguments(p)
    p.set_defaults(handler=main)


def main(args: argparse.Namespace) -> int:
    loaded = load_spec(args.spec)  # read once; the run and its learnt copy use this
    if not args.force:
        check_fit(args.spec, loaded.spec.env, PROTOCOLS[args.protocol])
    out = Path(args.out or f"pct-reorganise/{Path(args.spec).stem}-{args.protocol}")
    settings = ReorganiseSettings(
        spec=args.spec, protocol=args.protocol, episodes=args.episodes, out=out, seed=args.seed,
        walk_seed=args.walk_seed, max_frames=args.max_frames, limits=time_limits(args),
        command=shlex.join(["pct", *sys.argv[1:]]) if sys.argv[1:2] == ["reorganise"] else "")
    run = Reorganisation(settings, loaded=loaded)  # checked first, nothing written
    check_seeds(run.plan.seed, args.episodes)
    check_output_dir(out)
    plan = run.plan
    print(f"{plan.spec_name}: reorganising {', '.join(run.names)} over {args.episodes} "
          f"episode(s) (seeds {plan.seed}..{plan.seed + args.episodes - 1}), protocol "
          f"{args.protocol}" + (f", max {plan.max_frames} frames" if plan.max_frames else "")
          + f", walk seed {run.walk_seed} -> {out}", flush=True)
    rows = run.run()
    if rows:
        first, last = rows[0], rows[-1]
        print(f"intrinsic error {first.intrinsic_error:.4g} (episode 0) -> "
              f"{last.intrinsic_error:.4g} (episode {last.episode}); results: "
              f"{out / CSV_FILE}, {out / LEARNT_FILE}")
        best = best_row(rows)
        if best is not None:
            print(f"best: episode {best.episode} (intrinsic error {best.intrinsic_error:.4g}, "
                  f"the lowest): {out / BEST_FILE}")
    return 0
