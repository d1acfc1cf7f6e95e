"""How long `pct` takes to start: `pct --help` and `pct validate` of a shipped spec, as whole
processes (median and minimum of N runs). The first needs no verb's module; the second loads the
spec format, the plugins and the emulator.

    python benchmarks/startup.py [--runs 15]
"""

from __future__ import annotations

import argparse
import shutil
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def timed(command: list[str], runs: int) -> tuple[float, float]:
    seconds = []
    for _ in range(runs):
        start = time.perf_counter()
        subprocess.run(command, cwd=ROOT, capture_output=True, check=True)
        seconds.append(time.perf_counter() - start)
    return statistics.median(seconds), min(seconds)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=15)
    args = parser.parse_args()
    pct = shutil.which("pct") or str(Path(sys.executable).parent / "pct")
    for label, command in (("pct --help", [pct, "--help"]),
                           ("pct validate hierarchies/pong.yaml",
                            [pct, "validate", "hierarchies/pong.yaml"])):
        median, best = timed(command, args.runs)
        print(f"{label:40} median {median:.3f} s  min {best:.3f} s  ({args.runs} runs)")


if __name__ == "__main__":
    main()
