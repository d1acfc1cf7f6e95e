"""``pct tune SPEC``: search a spec's numeric parameters for the best mean score (reorganisation)."""

from __future__ import annotations

import argparse
import math
import shlex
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
    whole_number,
)
from pct_core.evaluation.fit import check_fit
from pct_core.evaluation.protocols import PROTOCOLS
from pct_core.paths import check_output_dir
from pct_core.spec.load import load_spec
from pct_core.tuning.ecoli import DEFAULT_STEP
from pct_core.tuning.study import METHODS, TuneSettings, Tuner, describe_values


def _step(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        value = math.nan
    if not 0.0 < value <= 1.0:
        raise argparse.ArgumentTypeError(f"expected a number in (0, 1], got {text!r}")
    return value


MAX_TRIALS = 100_000
"""The most trials a study may be asked for (each plays whole episodes)."""


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "tune", help=summary("tune"),
        description="Search the numeric parameters a spec marks as tunable (its tune: section, "
        "or --param) for the best mean score over N episodes under a protocol. Every trial plays "
        "the same seeds S..S+N-1, so trials compare fairly. Methods: ecoli (Powers' e-coli "
        "reorganisation, a random walk that keeps its direction while the score improves), tpe "
        "and cmaes (Optuna's samplers). Trials are kept in an Optuna study (DIR/study.db, or a "
        "database URL); running the same command again resumes it. Writes the best spec (a "
        "copy; the original is untouched), trials.csv and tune-curve.png into --out. Needs "
        "pip install 'pctagent[tune]'. See docs/tuning.md.")
    p.add_argument("spec", metavar="SPEC", help="hierarchy YAML file")
    p.add_argument("--protocol", choices=sorted(PROTOCOLS), required=True,
                   help="the environment and start rules every trial is played under")
    p.add_argument("--episodes", type=run_option("episodes"), metavar="N", required=True,
                   help="episodes per trial; the score of a trial is their mean")
    p.add_argument("--trials", type=whole_number(1, MAX_TRIALS), metavar="T", default=30,
                   help="trials in the study (those already in the storage count; default 30)")
    p.add_argument("--method", choices=METHODS, default="ecoli",
                   help="ecoli (default): Powers' reorganisation; tpe, cmaes: Optuna's samplers")
    p.add_argument("--param", action="append", default=[], metavar="PATH=LOW:HIGH[:log]",
                   help="tune PATH (e.g. units.distance.gain) in [LOW, HIGH], on a log scale "
                   "with :log; adds to or replaces the spec's tune: section; repeatable")
    p.add_argument("--seed", type=run_option("seed"), metavar="S",
                   help="seed of episode 0 of every trial (default: the spec's run.seed)")
    p.add_argument("--sampler-seed", type=run_option("seed"), metavar="K", default=0,
                   help="seed of the method's random choices (default 0): the same seeds give "
                   "the same study")
    p.add_argument("--step", type=_step, metavar="X", default=DEFAULT_STEP,
                   help=f"ecoli: length of one move in the normalised space (default "
                   f"{DEFAULT_STEP})")
    add_backend_arguments(p)
    p.add_argument("--study", type=directory_name, metavar="DIR|URL",
                   help="the study storage: a directory (DIR/study.db, SQLite) or a database "
                   "URL Optuna accepts (default: the --out directory)")
    p.add_argument("--out", type=directory_name, metavar="DIR",
                   help="output directory (default: pct-tune/<spec name>-<method>-<protocol>)")
    p.add_argument("--max-frames", type=run_option("max_frames"), metavar="F",
                   help="stop each episode after F emulator frames (for quick checks)")
    p.add_argument("--force", action="store_true",
                   help="tune the spec even if the protocol's frameskip is not one it is "
                   "written for (as pct eval --force)")
    p.add_argument("--no-bar", action="store_true",
                   help="print one line per trial instead of a progress bar")
    p.set_defaults(handler=main)


def main(args: argparse.Namespace) -> int:
    workers = backend_workers(args)
    loaded = load_spec(args.spec)  # read once; the tuner and every trial use this
    if not args.force:
        check_fit(args.spec, loaded.spec.env, PROTOCOLS[args.protocol])
    stem = Path(args.spec).stem
    out = Path(args.out or f"pct-tune/{stem}-{args.method}-{args.protocol}")
    settings = TuneSettings(
        spec=args.spec, protocol=args.protocol, episodes=args.episodes, trials=args.trials,
        method=args.method, seed=args.seed, sampler_seed=args.sampler_seed, step=args.step,
        max_frames=args.max_frames, backend=args.backend, workers=workers or 1,
        address=args.address, out=out, study=args.study, params=tuple(args.param),
        command=shlex.join(["pct", *sys.argv[1:]]) if sys.argv[1:2] == ["tune"] else "",
        limits=time_limits(args))
    tuner = Tuner(settings, loaded=loaded)  # spec and tune: checked first, nothing written
    check_seeds(tuner.plan.seed, args.episodes)
    check_output_dir(out)  # a file in the way, read-only, a name too long: one line, up front
    if args.study and "://" not in args.study:
        check_output_dir(args.study, option="--study")
    names = ", ".join(p.name + (" (log)" if p.log else "") for p in tuner.params)
    print(f"{tuner.plan.spec_name}: method {args.method}, {args.trials} trial(s) x "
          f"{args.episodes} episode(s) (seeds {tuner.seeds}), protocol {args.protocol}"
          + (f", max {tuner.plan.max_frames} frames" if tuner.plan.max_frames else "")
          + f"; tuning {names}; study {tuner.study_name} -> {out}", flush=True)
    outcome = tuner.run(bar=False if args.no_bar else None)
    best = outcome.best
    if best is None:
        print("pct tune: no trial scored (see the error column of "
              f"{out / 'trials.csv'})", file=sys.stderr)
        return 1
    first = outcome.records[0]
    print(f"best: trial {best.number}, mean score {best.score:.2f} over {args.episodes} "
          f"episode(s) ({describe_values(best.values, tuner.params)})"
          + (f"; the original values scored {first.score:.2f}" if first.score is not None
             else ""))
    print(f"played {outcome.ran} trial(s) now, {outcome.resumed} resumed from the study")
    print(f"results: {', '.join(str(f) for f in outcome.files)}")
    return 0
