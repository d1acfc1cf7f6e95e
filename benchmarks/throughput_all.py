"""Throughput of every shipped hierarchy against the bare emulator playing the same game.

Usage::

    python benchmarks/throughput_all.py [--frames 2000] [--rounds 10] [SPEC ...]

Runs :func:`throughput.measure` (see ``benchmarks/throughput.py``: the whole agent against
the emulator alone replaying the agent's own actions, alternated round by round, medians)
for each spec (default: every ``hierarchies/*.yaml`` but the bench manifest) under each
evaluation protocol it is written for (``paper``: frameskip 1, ``machado``: frameskip 4,
sticky actions; the environment ``pct eval --protocol`` plays, id and kwargs), one after the
other in this process. Prints one
line per spec and a table with the ratio (agent frames per second over the bare emulator's)
and whether it is at least ``--target`` (0.95, issue 27); writes
``benchmarks/results/throughput-all.json``.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from datetime import datetime, timezone
from pathlib import Path

from throughput import RESULTS, measure

from pct_core.evaluation.fit import written_for
from pct_core.evaluation.protocols import PROTOCOLS
from pct_core.spec.load import load_spec

ROOT = Path(__file__).resolve().parents[1]
NOT_SPECS = ("bench.yaml",)
"""Files in hierarchies/ that are not hierarchies."""


def protocols_of(spec: Path) -> list[str]:
    """The evaluation protocols whose frameskip the spec is written for."""
    fits = written_for(load_spec(spec).spec.env) or ()
    return [name for name in ("paper", "machado")
            if (PROTOCOLS[name].kwargs or {}).get("frameskip") in fits]


def shipped_specs() -> list[Path]:
    return [p for p in sorted((ROOT / "hierarchies").glob("*.yaml")) if p.name not in NOT_SPECS]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("specs", nargs="*", type=Path, help="specs (default: every shipped one)")
    parser.add_argument("--frames", type=int, default=2000,
                        help="emulator frames per measurement and round (default 2000)")
    parser.add_argument("--rounds", type=int, default=10, help="rounds per spec (default 10)")
    parser.add_argument("--target", type=float, default=0.95)
    parser.add_argument("--out", type=Path, default=RESULTS / "throughput-all.json")
    args = parser.parse_args(argv)
    rows = []
    for spec in args.specs or shipped_specs():
        name = spec.relative_to(ROOT) if spec.is_absolute() else spec
        for protocol in protocols_of(spec):
            result = measure(str(name), frames=args.frames, rounds=args.rounds, verbose=False,
                             protocol=protocol)
            rows.append(result)
            print(f"{name} ({protocol}): agent {result['agent_frames_per_s']:.0f} frames/s, bare "
                  f"{result['same_game_frames_per_s']:.0f}, ratio "
                  f"{result['ratio_same_game']:.3f} (replay identical "
                  f"{result['same_game_stretches_identical']}/{result['same_game_stretches']})",
                  flush=True)
    print(f"\n| spec | protocol | agent frames/s | bare frames/s | ratio | >= {args.target} |")
    print("|---|---|---|---|---|---|")
    for r in rows:
        print(f"| `{Path(r['spec']).name}` | {r['protocol']} | {r['agent_frames_per_s']:.0f} | "
              f"{r['same_game_frames_per_s']:.0f} | {r['ratio_same_game']:.3f} | "
              f"{'yes' if r['ratio_same_game'] >= args.target else 'no'} |")
    meeting = sum(r["ratio_same_game"] >= args.target for r in rows)
    print(f"\n{meeting} of {len(rows)} spec-protocol pairs at >= {args.target} of the bare emulator's speed; "
          f"load average {[round(x, 2) for x in os.getloadavg()]}")
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps({
        "target": args.target, "frames": args.frames, "rounds": args.rounds,
        "meeting": meeting, "specs": rows, "python": sys.version.split()[0],
        "when": datetime.now(timezone.utc).isoformat(timespec="seconds")}, indent=2) + "\n",
        encoding="utf-8")
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
