"""The cost of the control hierarchy alone: ``Hierarchy.step`` per step, for any spec.

Usage::

    python benchmarks/control_step.py hierarchies/breakout.yaml [--steps 2000] [--rounds 15]

The emulator and the perception plugin are left out: the hierarchy steps on
``--steps`` signal dicts holding the plugin's declared signals with values drawn
from a seeded generator (the numbers do not matter for the cost of a plain
tree; a hierarchy whose output functions branch on signals sees arbitrary
branches). Each round times all steps; the median and the minimum over rounds
are printed (on a shared machine the minimum is the cleaner figure), and the
lower quartile of the per-step times of chunks of ``--chunk`` steps (100) over
all rounds: on a loaded machine a round of 2,000 steps is seldom run without
being preempted, a chunk of 100 often is, so that figure moves least with the
load. All are written as JSON to ``benchmarks/results/control-step-<spec
name>.json`` (or ``--out``).

The script measures whatever ``pct_core`` it imports, so the same script
compares two versions: ``PYTHONPATH=/path/to/other/checkout:/path/to/other/checkout/plugins
python benchmarks/control_step.py SPEC``.
"""

from __future__ import annotations

import argparse
import json
import platform
import statistics
import sys
import time
from pathlib import Path

import numpy as np

from pct_core.control.hierarchy import Hierarchy
from pct_core.spec.check import load_checked_spec

RESULTS = Path(__file__).resolve().parent / "results"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("spec", help="hierarchy YAML file")
    parser.add_argument("--steps", type=int, default=2000, help="steps per round (default 2000)")
    parser.add_argument("--rounds", type=int, default=15, help="rounds (default 15)")
    parser.add_argument("--chunk", type=int, default=100,
                        help="steps per timed chunk for the lower-quartile figure (default 100)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", type=Path, help="JSON result file "
                        "(default benchmarks/results/control-step-<spec name>.json)")
    args = parser.parse_args(argv)

    checked = load_checked_spec(args.spec)
    hierarchy = Hierarchy(checked)
    hierarchy.reset()
    names = list(checked.provider.signals)
    rng = np.random.default_rng(args.seed)
    frames = [dict(zip(names, map(float, rng.uniform(-50.0, 50.0, len(names)))))
              for _ in range(args.steps)]
    per_step_us, chunk_us = [], []
    step, clock = hierarchy.step, time.perf_counter
    for _ in range(args.rounds):
        copies = [dict(s) for s in frames]  # the hierarchy adds press_rate to each dict
        seconds = 0.0
        for first in range(0, args.steps, args.chunk):
            chunk = copies[first:first + args.chunk]
            start = clock()
            for signals in chunk:
                step(signals)
            elapsed = clock() - start
            seconds += elapsed
            chunk_us.append(elapsed / len(chunk) * 1e6)
        per_step_us.append(seconds / args.steps * 1e6)
    result = {
        "spec": args.spec, "units": len(hierarchy.units), "steps": args.steps,
        "rounds": args.rounds, "median_us_per_step": round(statistics.median(per_step_us), 3),
        "min_us_per_step": round(min(per_step_us), 3),
        "chunk_steps": args.chunk,
        "chunk_p25_us_per_step": round(statistics.quantiles(chunk_us, n=4)[0], 3)
        if len(chunk_us) >= 2 else round(chunk_us[0], 3),
        "python": sys.version.split()[0], "machine": platform.machine(),
    }
    print(f"{checked.spec.name}: Hierarchy.step {result['median_us_per_step']:.2f} us median, "
          f"{result['min_us_per_step']:.2f} us min, {result['chunk_p25_us_per_step']:.2f} us "
          f"lower quartile of {args.chunk}-step chunks ({result['units']} units, {args.rounds} "
          f"rounds of {args.steps} steps)")
    out = args.out or RESULTS / f"control-step-{checked.spec.name}.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(result, indent=2) + "\n", encoding="utf-8")
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
