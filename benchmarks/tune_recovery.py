"""Can `pct tune` recover a deliberately detuned hierarchy? (issue 14's done criterion)

Starts from benchmarks/data/breakout-v5-detuned.yaml: hierarchies/breakout-v5.yaml with every
gain of the four-level tree multiplied by 0.3, its tune: section searching the four gains one
decade either side of the detuned values (log scale). Then, every step a `pct` command run as a
subprocess (each printed, so any number here can be re-made by hand):

1. the hand-tuned spec and the detuned one on the tuning seeds (S..S+N-1) under machado;
2. `pct tune --method ecoli` and `pct tune --method tpe` on the detuned spec, T trials of N
   episodes each (the same seeds), 2 workers;
3. the hand-tuned, detuned and both tuned specs on unseen seeds (U episodes from seed 1000).

Prints both curves (best mean so far against episodes spent), the recovery (best tuned mean
/ hand-tuned mean on the same seeds), the wall time of each study, and writes
benchmarks/results/tune-recovery.json and the plot docs/images/tune-recovery.png.
Studies resume: running the script again after a kill carries on.

Usage::

    nice -n 10 .venv/bin/python benchmarks/tune_recovery.py [--episodes 8] [--trials 40] \\
        [--workers 2] [--unseen 30] [--work pct-tune/recovery]
"""

from __future__ import annotations

import argparse
import csv
import json
import shlex
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
HAND = "hierarchies/breakout-v5.yaml"
DETUNED = "benchmarks/data/breakout-v5-detuned.yaml"
RESULTS = ROOT / "benchmarks" / "results" / "tune-recovery.json"
IMAGE = ROOT / "docs" / "images" / "tune-recovery.png"
PCT = str(Path(sys.executable).with_name("pct"))


def pct(*args: str) -> float:
    """Run one `pct` command (printed first); return its wall time in seconds."""
    print("$ pct " + shlex.join(args), flush=True)
    start = time.monotonic()
    subprocess.run([PCT, *args], check=True, cwd=ROOT, stdout=subprocess.DEVNULL)
    return time.monotonic() - start


def evaluate(spec: str, out: Path, episodes: int, seed: int, workers: int) -> dict:
    pct("eval", spec, "--protocol", "machado", "--episodes", str(episodes), "--seed", str(seed),
        "--workers", str(workers), "--out", str(out), "--no-plot")
    summary = json.loads((out / "summary.json").read_text())
    return {"spec": spec, "episodes": summary["n"], "seeds": f"{seed}-{seed + episodes - 1}",
            "mean": summary["mean"], "median": summary["median"], "std": summary["std"],
            "command": f"pct eval {spec} --protocol machado --episodes {episodes} --seed {seed}"}


def tune(method: str, out: Path, args: argparse.Namespace) -> dict:
    command = ["tune", DETUNED, "--protocol", "machado", "--episodes", str(args.episodes),
               "--trials", str(args.trials), "--method", method, "--seed", str(args.seed),
               "--workers", str(args.workers), "--out", str(out), "--no-bar"]
    wall = pct(*command)
    summary = json.loads((out / "tune-summary.json").read_text())
    with open(out / "trials.csv", newline="") as handle:
        rows = list(csv.DictReader(handle))
    curve = [[int(r["episodes_spent"]), float(r["best_so_far"])] for r in rows if r["best_so_far"]]
    return {"method": method, "command": "pct " + shlex.join(command).replace(str(out), "OUT"),
            "trials": summary["trials"], "episodes_spent": summary["episodes_spent"],
            "trial_wall_seconds": summary["wall_seconds"], "wall_seconds_this_run": round(wall, 1),
            "first_trial_score": summary["first_trial_score"],
            "best_score": summary["best_score"], "best_trial": summary["best_trial"],
            "best_values": summary["best_values"], "curve": curve,
            "best_spec": str(next(out.glob("*-tuned.yaml")))}


def episodes_to_reach(curve: list[list[float]], level: float) -> int | None:
    return next((int(spent) for spent, best in curve if best >= level), None)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=int, default=8, help="episodes per trial")
    parser.add_argument("--trials", type=int, default=40, help="trials per method")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--seed", type=int, default=0, help="first tuning seed")
    parser.add_argument("--unseen", type=int, default=30, help="episodes on unseen seeds")
    parser.add_argument("--unseen-seed", type=int, default=1000)
    parser.add_argument("--methods", default="ecoli,tpe")
    parser.add_argument("--work", default="pct-tune/recovery", help="where studies and runs go")
    args = parser.parse_args()
    work = ROOT / args.work
    seeds = f"{args.seed}-{args.seed + args.episodes - 1}"

    tuning = {name: evaluate(spec, work / f"eval-{name}-tuning", args.episodes, args.seed,
                             args.workers) for name, spec in (("hand", HAND), ("detuned", DETUNED))}
    studies = {m: tune(m, work / m, args) for m in args.methods.split(",")}
    unseen = {name: evaluate(spec, work / f"eval-{name}-unseen", args.unseen, args.unseen_seed,
                             args.workers)
              for name, spec in [("hand", HAND), ("detuned", DETUNED)]
              + [(m, s["best_spec"]) for m, s in studies.items()]}

    hand = tuning["hand"]["mean"]
    print(f"\ntuning seeds {seeds} (machado, {args.episodes} episodes): hand-tuned "
          f"{hand:.2f}, detuned {tuning['detuned']['mean']:.2f}")
    for m, s in studies.items():
        s["recovery"] = s["best_score"] / hand if hand else None
        s["episodes_to_90_percent"] = episodes_to_reach(s["curve"], 0.9 * hand)
        print(f"{m}: best {s['best_score']:.2f} = {100 * s['recovery']:.0f}% of hand-tuned after "
              f"{s['trials']} trials, {s['episodes_spent']} episodes, "
              f"{s['trial_wall_seconds'] / 60:.1f} min of trials (>= 90% after "
              f"{s['episodes_to_90_percent']} episodes); values {s['best_values']}")
        print("  curve (episodes spent, best so far): "
              + " ".join(f"{int(a)}:{b:.1f}" for a, b in s["curve"]))
    print(f"unseen seeds {args.unseen_seed}-{args.unseen_seed + args.unseen - 1} "
          f"({args.unseen} episodes): "
          + ", ".join(f"{name} {u['mean']:.2f}" for name, u in unseen.items()))

    document = {
        "what": "pct tune recovering breakout-v5 from every gain x 0.3, protocol machado",
        "command": "nice -n 10 .venv/bin/python benchmarks/tune_recovery.py " + shlex.join(
            sys.argv[1:]),
        "episodes_per_trial": args.episodes, "trials": args.trials, "workers": args.workers,
        "tuning_seeds": seeds, "tuning": tuning, "studies": studies, "unseen": unseen,
        "updated": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
    }
    RESULTS.write_text(json.dumps(document, indent=2) + "\n")
    print(f"wrote {RESULTS.relative_to(ROOT)}")
    sys.path.insert(0, str(ROOT))
    from pct_core.tuning.plot import write_curves
    drawn = write_curves(
        IMAGE, {f"{m} ({s['trials']} trials x {args.episodes} episodes)":
                ([a for a, _ in s["curve"]], [b for _, b in s["curve"]])
                for m, s in studies.items()},
        f"pct tune on breakout-v5 detuned (gains x 0.3), machado, seeds {seeds}",
        lines={f"hand-tuned {hand:.1f}": hand, f"90%: {0.9 * hand:.1f}": 0.9 * hand,
               f"detuned {tuning['detuned']['mean']:.1f}": tuning["detuned"]["mean"]})
    if drawn:
        print(f"wrote {IMAGE.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
