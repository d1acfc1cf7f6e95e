"""``pct explore ENV_ID``: what a plugin author needs to know about a game, from a scripted run."""

from __future__ import annotations

import argparse

from pct_core.commands import summary
from pct_core.commands.options import whole_number
from pct_core.errors import UsageError
from pct_core.games import file_stem
from pct_core.paths import check_output_dir


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("explore", help=summary("explore"),
                       description="Play a short scripted run on ENV_ID (NOOPs, then each action "
                       "pressed and released) and write DIR/report.md with pictures (frames with "
                       "a pixel grid), the distinct colours with their pixel counts and extents, "
                       "the objects found per frame, which object the actions move (the player) "
                       "and how (pixels per frame against frames pressed, the lag after "
                       "release), which objects move by themselves, DIR/explore.json (the same "
                       "as data) and DIR/suggested.yaml (a starting hierarchy with the generic "
                       "'objects' perception). See docs/new-game.md.")
    p.add_argument("env_id", metavar="ENV_ID", help="a gymnasium id, e.g. ALE/Kaboom-v5")
    p.add_argument("--out", metavar="DIR",
                   help="output directory (default: explore-<game>); an earlier report there "
                   "is kept unless --force")
    p.add_argument("--force", action="store_true",
                   help="replace the report, explore.json and suggested.yaml already in DIR")
    p.add_argument("--noops", type=whole_number(0, 5000), default=60, metavar="N",
                   help="NOOP frames before the first press (0-5000, default 60)")
    p.add_argument("--press", type=whole_number(1, 500), default=12, metavar="N",
                   help="frames each action is pressed (1-500, default 12)")
    p.add_argument("--release", type=whole_number(1, 500), default=24, metavar="N",
                   help="frames released after each press (1-500, default 24)")
    p.add_argument("--frameskip", type=whole_number(1, 16), default=1, metavar="K",
                   help="emulator frames per step (1-16, default 1: per-frame dynamics)")
    p.add_argument("--seed", type=whole_number(0, 2**31 - 1), default=0, metavar="S")
    p.add_argument("--starts", type=whole_number(1, 20), default=3, metavar="N",
                   help="controllability probes: emulator states (seeds S, S+1, ...) each "
                   "action is pressed from and compared with no press (1-20, default 3)")
    p.add_argument("--probe-frames", type=whole_number(1, 200), default=8, metavar="N",
                   help="frames each probe holds its action (1-200, default 8)")
    p.add_argument("--trial-frames", type=whole_number(0, 100000), default=3000, metavar="N",
                   help="frames of the trial game that picks suggested.yaml among the "
                   "candidate hierarchies, played to game over or this cap (4 times it for "
                   "the unfinished ones when others ended; 0: no trial, the first candidate; "
                   "default 3000)")
    p.set_defaults(handler=main)


OUTPUTS = ("report.md", "explore.json", "suggested.yaml")
"""What `pct explore` writes into its directory (with the pictures)."""




def main(args: argparse.Namespace) -> int:
    from pct_core.explore.analysis import explore
    from pct_core.explore.control import judge, run_probes
    from pct_core.explore.report import whose, write_report
    from pct_core.explore.script import run_script
    from pct_core.explore.trial import trial

    if args.out is not None and not args.out.strip():
        raise UsageError("--out '': give a directory name (an empty one would write into the "
                         "current directory)")
    _check_env_id(args.env_id)  # before --out is made: an unknown id leaves nothing behind
    out = check_output_dir(args.out or f"explore-{file_stem(args.env_id)}")
    earlier = [name for name in OUTPUTS if (out / name).exists()]
    if earlier and not args.force:
        raise UsageError(f"--out {out}: holds an earlier report ({', '.join(earlier)}); "
                         "choose another --out, or --force to replace it")
    run = run_script(args.env_id, noops=args.noops, press=args.press, release=args.release,
                     seed=args.seed, frameskip=args.frameskip)
    control = judge(run_probes(args.env_id, starts=args.starts, noops=args.noops,
                               press=args.probe_frames, seed=args.seed))
    exploration = explore(run, control)
    suggestion = write_report(exploration, out, f"{file_stem(args.env_id)}-objects",
                              trial(args.trial_frames, args.seed) if args.trial_frames else None)
    player = exploration.player
    print(f"{args.env_id}: {len(run.rgb)} frames, {len(exploration.colours)} colours, "
          f"{len(exploration.tracks)} objects tracked")
    if player is None:
        print("player: none found (no object moved with the actions)")
    else:
        rows = player.rows()
        print(f"player: colours {[list(c) for c in player.colours()]}, rows {rows[0]}-{rows[1]}, "
              f"moves along {player.axis} at up to {player.speed():g} px per frame")
        for r in player.responses:
            print(f"  {r.action:12s} {r.direction:+d}{player.axis}  top {r.speed:g} px/frame, "
                  f"lag {r.onset_lag}, keeps moving {r.release_lag} frames after release")
    for mover in exploration.movers[:5]:
        w, h = mover.track.size()
        print(f"moves by itself: #{mover.track.id} colours "
              f"{[list(c) for c in mover.track.colours()]} {w}x{h} px, {mover.speed:g} px/frame"
              + (f", appeared after {mover.appeared_after}" if mover.appeared_after else ""))
    for line in whose(exploration):
        print(line)
    if suggestion.trials:
        print("suggested.yaml: " + suggestion.kind + " (trial scores: "
              + ", ".join(f"{k} {v:g}" for k, v in suggestion.trials) + ")")
    print(f"wrote {out / 'report.md'}, {out / 'explore.json'}, {out / 'suggested.yaml'}")
    return 0


def _check_env_id(env_id: str) -> None:
    """An id gymnasium does not know, or not an ALE game: the usage error explore's run gives."""
    from pct_core.binding.envs import env_info
    from pct_core.errors import EnvError
    from pct_core.spec.model import EnvSpec

    try:
        env_info(EnvSpec(id=env_id))
    except EnvError as exc:
        raise UsageError(str(exc)) from None
