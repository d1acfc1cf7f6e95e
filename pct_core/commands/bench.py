"""``pct bench [SPEC...]``: every game of the benchmark under one protocol, and the table."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from pct_core.bench.manifest import BENCH_PROTOCOLS, DEFAULT_MANIFEST, load_manifest
from pct_core.bench.run import (
    BENCH_JSON,
    BENCH_MD,
    BENCH_PNG,
    Selected,
    from_manifest,
    make_jobs,
    play,
    write_table,
)
from pct_core.bench.table import render
from pct_core.commands import summary
from pct_core.commands.eval import format_speed
from pct_core.commands.options import (
    add_backend_arguments,
    backend_workers,
    check_seeds,
    directory_name,
    run_option,
    time_limits,
)
from pct_core.errors import UsageError
from pct_core.games import game_name
from pct_core.plugins.registry import load_plugins
from pct_core.spec.load import LoadedSpec, load_spec


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "bench", help=summary("bench"),
        description="Play each game's spec (from the manifest, hierarchies/bench.yaml, or the "
        "SPECs given) under the protocol for N episodes (seeds S..S+N-1) into DIR/<Game>, and a "
        "uniformly random agent into DIR/<Game>-random: ordinary `pct eval` results "
        "directories, resumed when they exist (rerunning plays only what is missing). Then "
        "write DIR/bench.md, DIR/bench.json and DIR/bench.png: per game the mean with its 95% "
        "CI, the measured random agent, the published random, human, DQN, Agent57 and MuZero "
        "figures, the human-normalised score (HNS) and marks for >= human and > Agent57; over "
        "the Atari-57 games the median, IQM and mean HNS with stratified-bootstrap 95% CIs "
        "(Agarwal et al. 2021). `pct report DIR` shows the table again. See docs/bench.md.")
    p.add_argument("specs", nargs="*", metavar="SPEC",
                   help="hierarchy YAML files to play (their games come from their env ids); "
                   "default: the manifest's specs for the protocol")
    p.add_argument("--manifest", metavar="FILE",
                   help="the benchmark manifest (default: hierarchies/bench.yaml in the current "
                   "directory, else the one beside the shipped hierarchies)")
    p.add_argument("--protocol", choices=BENCH_PROTOCOLS, required=True,
                   help="paper: frameskip 1, 0-30 no-op starts; machado: frameskip 4, sticky "
                   "actions 0.25, all 18 actions (docs/protocols.md)")
    p.add_argument("--episodes", type=run_option("episodes"), metavar="N", required=True,
                   help="episodes per game (and per random agent)")
    p.add_argument("--seed", type=run_option("seed"), metavar="S", default=0,
                   help="seed of episode 0 of every game; episode i plays S+i (default 0)")
    p.add_argument("--out", type=directory_name, metavar="DIR",
                   help="benchmark directory (default: pct-bench/<protocol>-seed<S>)")
    add_backend_arguments(p)
    p.add_argument("--max-frames", type=run_option("max_frames"), metavar="F",
                   help="stop each episode after F emulator frames (quick checks: the table "
                   "says it is not a full-length evaluation)")
    p.add_argument("--no-random", action="store_true",
                   help="do not play the random agent (the table then has only the published "
                   "random figures)")
    p.add_argument("--no-plot", action="store_true",
                   help="do not draw the bar chart of human-normalised scores (bench.png)")
    p.add_argument("--force", action="store_true",
                   help="play a spec even if the protocol's frameskip is not the one it is "
                   "written for")
    p.set_defaults(handler=main)


def default_manifest() -> Path:
    here = Path("hierarchies/bench.yaml")
    return here if here.is_file() else DEFAULT_MANIFEST


def select(args: argparse.Namespace) -> tuple[list[Selected], str, dict[str, LoadedSpec]]:
    """The games to play, where they came from (the manifest's path, or ``SPEC arguments``),
    and the specs already read to tell their games (handed on, not read again)."""
    if not args.specs:
        manifest = load_manifest(args.manifest or default_manifest())
        return from_manifest(manifest, args.protocol), str(manifest.file), {}
    if args.manifest:
        raise UsageError("give SPEC arguments or --manifest, not both")
    selected, seen, loaded = [], {}, {}
    for spec in args.specs:
        loaded[spec] = load_spec(spec)
        game = game_name(loaded[spec].spec.env.id)
        if game is None:
            raise UsageError(f"{spec}: cannot tell its game from its env id")
        if game in seen:
            raise UsageError(f"{spec} and {seen[game]} both play {game}: one spec per game")
        seen[game] = spec
        selected.append(Selected(game, spec))
    return selected, "SPEC arguments", loaded


def main(args: argparse.Namespace) -> int:
    workers = backend_workers(args)
    check_seeds(args.seed, args.episodes)
    selected, source, loaded = select(args)
    out = Path(args.out or f"pct-bench/{args.protocol}-seed{args.seed}")
    registry = load_plugins()
    jobs = make_jobs(selected, out, args.protocol, seed=args.seed, max_frames=args.max_frames,
                     force=args.force, with_random=not args.no_random, registry=registry,
                     loaded_specs=loaded)
    playing = [s.game for s in selected if s.spec is not None]
    skipped = [f"{s.game} ({s.note})" for s in selected if s.spec is None]
    print(f"pct bench: protocol {args.protocol}, {len(playing)} game(s) from {source}: "
          f"{', '.join(playing)}; {args.episodes} episode(s) each, seeds {args.seed}-"
          f"{args.seed + args.episodes - 1}" + ("" if args.no_random else ", and a random agent")
          + (f", max {args.max_frames} frames" if args.max_frames else "") + f" -> {out}",
          flush=True)
    if skipped:
        print(f"pct bench: skipped under {args.protocol}: {'; '.join(skipped)}", flush=True)
    outcomes = play(jobs, args.episodes, backend=args.backend, workers=workers,
                    address=args.address, bar=None, stdout=sys.stdout,
                    limits=time_limits(args))
    settings = {"protocol": args.protocol, "seed": args.seed, "episodes": args.episodes,
                "max_frames": args.max_frames, "random": not args.no_random, "manifest": source}
    document = write_table(out, selected, settings, chart=not args.no_plot)
    print(render(document), end="")
    ran = sum(o.ran for o in outcomes)
    if ran:
        print(format_speed(sum(o.frames_played for o in outcomes),
                          sum(o.play_seconds for o in outcomes)), flush=True)
    print(f"played {ran} episode(s) now, {sum(o.skipped for o in outcomes)} already finished; "
          f"table: {out / BENCH_MD}, {out / BENCH_JSON}"
          + (f", {out / BENCH_PNG}" if (out / BENCH_PNG).exists() else ""), flush=True)
    failed = [f"{job.game}{'' if job.agent == 'hierarchy' else '-' + job.agent}"
              for job, o in zip(jobs, outcomes) if o.failed]
    if failed:
        print(f"pct bench: episodes failed in {', '.join(failed)}: see the error column of "
              "their episodes.csv; run the same command again to retry them", file=sys.stderr)
        return 1
    return 0
