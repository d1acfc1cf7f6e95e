"""Cross-check recorded scores of a `pct eval` run against the points the game itself holds.

Usage::

    python benchmarks/freeze_check.py RESULTS_DIR [--frozen 5] [--episodes 3,17]

Replays episodes of a results directory (``DIR/spec.yaml``, the episode's seed, the run's no-op
range and frame limit: what ``pct run DIR/spec.yaml --seed S+i`` plays) and, after every step the
episode loop counts, reads the score the game keeps in its RAM (an independent oracle, used here
and in tests only: the agent perceives pixels). Pong: RAM[14] - RAM[13] (our points minus the
computer's); Breakout: the BCD score RAM[76] * 100 + RAM[77]. For each episode it prints the
score in episodes.csv, the replayed score, the RAM's score at the last counted step, the end
reason and the reward a freeze paid (not counted). With ``--frozen N`` the first N frozen
episodes are checked (default 5).

Writes ``benchmarks/results/freeze-check-<dir name>.json`` (or ``--out``).
"""

from __future__ import annotations

import argparse
import csv
import json
import sys
from pathlib import Path

import numpy as np

from pct_core.binding.check import load_checked_spec
from pct_core.binding.envs import make_env
from pct_core.games import game_name
from pct_core.play.agent import Agent
from pct_core.play.runner import run_episode

RESULTS = Path(__file__).resolve().parent / "results"


def _bcd(byte: int) -> int:
    return (byte >> 4) * 10 + (byte & 0x0F)


ORACLES = {
    "Pong": lambda ram: int(ram[14]) - int(ram[13]),
    "Breakout": lambda ram: _bcd(int(ram[76])) * 100 + _bcd(int(ram[77])),
}
"""The score the game holds in RAM, per game (RAM addresses: OCAtari, AtariARI)."""


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("dir", type=Path, help="a `pct eval` results directory")
    parser.add_argument("--frozen", type=int, default=5, help="check the first N frozen episodes")
    parser.add_argument("--episodes", help="comma-separated episode indices to check as well")
    parser.add_argument("--out", type=Path)
    args = parser.parse_args(argv)

    manifest = json.loads((args.dir / "run.json").read_text())
    with open(args.dir / "episodes.csv", newline="", encoding="utf-8") as handle:
        latest = {int(r["episode"]): r for r in csv.DictReader(handle)}
    chosen = [i for i, r in sorted(latest.items()) if r.get("end_reason") == "frozen"][:args.frozen]
    if args.episodes:
        chosen += [int(i) for i in args.episodes.split(",") if int(i) not in chosen]
    checked = load_checked_spec(str(args.dir / "spec.yaml"))
    game = game_name(checked.spec.env.id)
    oracle = ORACLES[game]
    env = make_env(checked.spec.env)
    ale = env.unwrapped.ale
    checks = []
    for index in chosen:
        row = latest[index]
        last = {"ram": None}

        def watch(step, frame, action, reward, info, agent) -> None:
            last["ram"] = np.array(ale.getRAM())

        result = run_episode(env, Agent(checked), int(row["seed"]),
                             noop_max=manifest.get("noop_max", 0),
                             max_frames=manifest.get("max_frames"), observer=watch)
        ram_score = oracle(last["ram"])
        check = {"episode": index, "seed": int(row["seed"]), "recorded": float(row["score"]),
                 "replayed": result.score, "ram_score": ram_score, "frames": result.frames,
                 "end_reason": result.end_reason, "freeze_reward": result.freeze_reward,
                 "env_return_with_freeze": result.score + result.freeze_reward,
                 "agree": float(row["score"]) == result.score == ram_score}
        checks.append(check)
        print(f"episode {index} (seed {check['seed']}): recorded {check['recorded']:g}  replayed "
              f"{result.score:g}  RAM {ram_score:g}  frames {result.frames}  "
              f"{result.end_reason}  freeze reward {result.freeze_reward:+g} (not counted)  "
              + ("agree" if check["agree"] else "DISAGREE"), flush=True)
    env.close()
    out = args.out or RESULTS / f"freeze-check-{args.dir.name}.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps({"dir": args.dir.name, "game": game, "checks": checks}, indent=2)
                   + "\n", encoding="utf-8")
    print(f"{sum(c['agree'] for c in checks)}/{len(checks)} agree; wrote {out}")
    return 0 if all(c["agree"] for c in checks) else 1


if __name__ == "__main__":
    sys.exit(main())
