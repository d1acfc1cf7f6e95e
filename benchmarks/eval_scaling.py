"""How well does `pct eval` scale over local cores, and what does a worker cost in memory?

Plays the same episodes (a spec under a protocol, seeds 0..N-1, each cut at a
fixed number of frames so every episode is the same amount of work) three ways:

* ``serial``: the bare loop in this process, one :class:`EpisodePlayer` playing
  every episode (no pool, no results directory): the reference;
* ``pool-1``: :func:`pct_core.evaluation.runner.evaluate` with the process
  backend and 1 worker, results written to a temporary directory;
* ``pool-2``: the same with 2 workers;
* ``split-2``: no pool at all: two forked processes each run the bare loop on
  half of the episodes. This is the machine's own two-core scaling (shared
  caches, memory bandwidth, a noisy neighbour), which no pool can beat.

It reports episodes per minute, the speed-up over serial, and the overhead per
core: ``workers * time / serial_time - 1`` (0 means every core does as much
useful work as the serial loop; the target is < 10%). ``pool-2`` against
``split-2`` separates what the pool itself costs from what the machine loses
by running two processes at once. Peak
memory per worker is the largest ``peak_rss_mb`` in the rows (the worker's
``ru_maxrss``; a forked worker shares the parent's pages, so this is an upper
bound on what it adds), and, for a worker that starts from nothing (as a Ray
worker or a spawned process does), the peak of a fresh ``pct eval --backend
serial`` process. Target: < 300 MB per worker.

Each configuration is run ``--repeats`` times, interleaved, and the fastest
run is kept (the machine is shared: other load only ever slows a run down).
Numbers go to stdout and to benchmarks/results/eval_scaling.json.

Usage::

    .venv/bin/python benchmarks/eval_scaling.py [--episodes 6] [--max-frames 5000] [--repeats 3]
"""

from __future__ import annotations

import argparse
import csv
import io
import json
import multiprocessing
import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from pct_core.evaluation.episode import EpisodePlayer, versions_of
from pct_core.evaluation.plan import make_plan
from pct_core.evaluation.runner import evaluate
from pct_core.plugins.registry import load_plugins

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "benchmarks" / "results" / "eval_scaling.json"


def run_serial(plan, prepared, episodes: int) -> tuple[float, list[dict]]:
    player = EpisodePlayer(plan, prepared)
    start = time.perf_counter()
    rows = [player.play(i, plan.seed + i) for i in range(episodes)]
    elapsed = time.perf_counter() - start
    player.close()
    return elapsed, rows


def _play_share(plan, prepared, indices: list[int], queue) -> None:
    player = EpisodePlayer(plan, prepared)
    queue.put([player.play(i, plan.seed + i) for i in indices])
    player.close()


def run_split(plan, prepared, episodes: int, workers: int) -> tuple[float, list[dict]]:
    """The episodes dealt over ``workers`` forked processes, with no pool machinery."""
    context = multiprocessing.get_context("fork")
    queue = context.Queue()
    start = time.perf_counter()
    processes = [context.Process(target=_play_share,
                                 args=(plan, prepared, list(range(w, episodes, workers)), queue))
                 for w in range(workers)]
    for process in processes:
        process.start()
    rows = [row for _ in processes for row in queue.get()]
    for process in processes:
        process.join()
    return time.perf_counter() - start, rows


def run_pool(plan, prepared, episodes: int, workers: int) -> tuple[float, list[dict]]:
    with tempfile.TemporaryDirectory() as tmp:
        start = time.perf_counter()
        evaluate(plan, Path(tmp) / "results", episodes, backend="process", workers=workers,
                 bar=False, stdout=io.StringIO(), plot=False, prepared=prepared)
        elapsed = time.perf_counter() - start
        with open(Path(tmp) / "results" / "episodes.csv", newline="") as handle:
            rows = list(csv.DictReader(handle))
    return elapsed, rows


def fresh_process_peak(spec: str, protocol: str, max_frames: int) -> float | None:
    """Peak RSS (MB) of a standalone `pct eval --backend serial` playing one episode."""
    pct = Path(sys.executable).with_name("pct")
    with tempfile.TemporaryDirectory() as tmp:
        subprocess.run([str(pct), "eval", spec, "--episodes", "1", "--protocol", protocol,
                        "--backend", "serial", "--max-frames", str(max_frames), "--no-plot",
                        "--out", str(Path(tmp) / "r")], check=True, capture_output=True)
        with open(Path(tmp) / "r" / "episodes.csv", newline="") as handle:
            row = next(csv.DictReader(handle))
    return float(row["peak_rss_mb"]) if row["peak_rss_mb"] else None


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--spec", default=str(ROOT / "hierarchies" / "breakout.yaml"))
    parser.add_argument("--protocol", default="paper")
    parser.add_argument("--episodes", type=int, default=6)
    parser.add_argument("--max-frames", type=int, default=5000)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--out", default=str(RESULTS))
    args = parser.parse_args()

    registry = load_plugins()
    plan, checked = make_plan(args.spec, args.protocol, max_frames=args.max_frames,
                              registry=registry)
    prepared = (checked, versions_of(checked, registry))
    run_serial(plan, prepared, 1)  # warm up: first env creation, imports, caches

    configs = {"serial": lambda: run_serial(plan, prepared, args.episodes),
               "pool-1": lambda: run_pool(plan, prepared, args.episodes, 1),
               "pool-2": lambda: run_pool(plan, prepared, args.episodes, 2),
               "split-2": lambda: run_split(plan, prepared, args.episodes, 2)}
    times: dict[str, list[float]] = {name: [] for name in configs}
    scores: dict[str, list[str]] = {}
    peaks: dict[str, float] = {}
    load_before = os.getloadavg()
    for _ in range(args.repeats):
        for name, run in configs.items():
            elapsed, rows = run()
            times[name].append(elapsed)
            scores[name] = [f"{float(r['score']):g}" for r in sorted(rows, key=lambda r: int(r["episode"]))]
            rss = [float(r["peak_rss_mb"]) for r in rows if r.get("peak_rss_mb") not in ("", None)]
            if rss and name.startswith("pool"):
                peaks[name] = max(peaks.get(name, 0.0), max(rss))
    load_after = os.getloadavg()
    assert scores["serial"] == scores["pool-1"] == scores["pool-2"] == scores["split-2"], scores

    best = {name: min(values) for name, values in times.items()}
    serial = best["serial"]
    frames = args.episodes * args.max_frames
    report = {
        "what": "pct eval scaling over local processes (see benchmarks/eval_scaling.py)",
        "spec": os.path.relpath(args.spec, ROOT), "protocol": args.protocol,
        "episodes": args.episodes, "max_frames": args.max_frames, "repeats": args.repeats,
        "machine": {"cpus": os.cpu_count(), "platform": platform.platform(),
                    "python": platform.python_version(),
                    "load_average_before": [round(x, 2) for x in load_before],
                    "load_average_after": [round(x, 2) for x in load_after]},
        "versions": prepared[1],
        "noisy": "the machine's cores are shared with other work; compare only within one run",
        "seconds_all_runs": {k: [round(v, 3) for v in vs] for k, vs in times.items()},
        "results": {},
        "scores": scores["serial"],
        "fresh_process_peak_rss_mb": fresh_process_peak(args.spec, args.protocol, args.max_frames),
        "parent_peak_rss_mb": round(__import__("resource").getrusage(
            __import__("resource").RUSAGE_SELF).ru_maxrss / 1024, 1),
    }
    print(f"{args.episodes} episodes of {args.max_frames} frames ({report['spec']}, protocol "
          f"{args.protocol}), best of {args.repeats}; load average {load_before[0]:.2f} -> "
          f"{load_after[0]:.2f} on {os.cpu_count()} cores (noisy: shared machine)")
    print(f"{'config':8} {'seconds':>8} {'episodes/min':>13} {'frames/s':>9} {'speed-up':>9} "
          f"{'overhead/core':>14} {'peak RSS/worker':>16}")
    for name, seconds in best.items():
        workers = 1 if name == "serial" else int(name.split("-")[1])
        overhead = workers * seconds / serial - 1
        entry = {"seconds": round(seconds, 3),
                 "episodes_per_minute": round(args.episodes / seconds * 60, 1),
                 "frames_per_second": round(frames / seconds),
                 "speedup_over_serial": round(serial / seconds, 3),
                 "overhead_per_core": round(overhead, 4),
                 "peak_rss_mb_per_worker": peaks.get(name)}
        report["results"][name] = entry
        peak = f"{peaks[name]:.0f} MB" if name in peaks else "-"
        print(f"{name:8} {seconds:8.2f} {entry['episodes_per_minute']:13.1f} "
              f"{entry['frames_per_second']:9d} {entry['speedup_over_serial']:9.2f} "
              f"{overhead:+14.1%} {peak:>16}")
    pool_vs_split = best["pool-2"] / best["split-2"] - 1
    report["pool_2_over_split_2"] = round(pool_vs_split, 4)
    print(f"pool-2 against split-2 (the pool's own cost with 2 workers): {pool_vs_split:+.1%}")
    print(f"a worker started from nothing (fresh process) peaks at "
          f"{report['fresh_process_peak_rss_mb']} MB; this process at "
          f"{report['parent_peak_rss_mb']} MB")
    targets = {"overhead_per_core_below_10pct": {
        k: v["overhead_per_core"] < 0.10 for k, v in report["results"].items() if k != "serial"},
        "pool_2_over_split_2_below_10pct": pool_vs_split < 0.10,
        "peak_rss_below_300mb": all(v < 300 for v in peaks.values())
        and (report["fresh_process_peak_rss_mb"] or 0) < 300}
    report["targets_met"] = targets
    print(f"targets: {json.dumps(targets)}")
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(json.dumps(report, indent=2) + "\n")
    print(f"written to {os.path.relpath(args.out, ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
