"""A hierarchy's mean score beside a uniformly random agent's, on the same settings and seeds.

Usage::

    python benchmarks/vs_random.py docs/examples/space_invaders/space_invaders.yaml \
        [--episodes 10] [--seed 0] [--random-seed 12345] [--max-frames F] [--out FILE]

Both agents play ``--episodes`` episodes of the environment the spec describes
(same id and kwargs), episode ``i`` with seed ``seed + i`` and the spec's no-op
start (``run.noop_max``), through the same episode loop
(:func:`pct_core.play.runner.run_episode`). The random agent draws each action
uniformly from the game's actions with a generator seeded from
``[random_seed, episode seed]``, so its numbers repeat too. The table is
printed and written as JSON to ``benchmarks/results/vs-random-<spec name>.json``
(or ``--out``). The spec's perception plugin must be installed
(``pip install docs/examples/space_invaders``).
"""

from __future__ import annotations

import argparse
import json
import platform
import statistics
import sys
from datetime import datetime, timezone
from pathlib import Path

import numpy as np

from pct_core.control.agent import Agent
from pct_core.play.envs import make_env
from pct_core.play.runner import EpisodeResult, run_episode
from pct_core.spec.check import load_checked_spec

RESULTS = Path(__file__).resolve().parent / "results"


class RandomAgent:
    """Uniformly random actions; the generator is re-seeded for every episode."""

    def __init__(self, actions: int, random_seed: int) -> None:
        self.actions, self.random_seed = actions, random_seed
        self.rng = np.random.default_rng(random_seed)

    def start(self, episode_seed: int) -> None:
        self.rng = np.random.default_rng([self.random_seed, episode_seed])

    def reset(self, frame: np.ndarray, seed: int | None = None) -> None:
        pass

    def act(self, frame: np.ndarray) -> int:
        return int(self.rng.integers(self.actions))


def summary(results: list[EpisodeResult]) -> dict:
    scores = [r.score for r in results]
    return {"episodes": len(scores), "mean": statistics.fmean(scores),
            "stdev": statistics.stdev(scores) if len(scores) > 1 else 0.0,
            "median": statistics.median(scores), "min": min(scores), "max": max(scores),
            "mean_frames": statistics.fmean(r.frames for r in results),
            "scores": scores}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("spec")
    parser.add_argument("--episodes", type=int, default=10)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--random-seed", type=int, default=12345)
    parser.add_argument("--max-frames", type=int, default=None)
    parser.add_argument("--out", type=Path, default=None)
    args = parser.parse_args(argv)

    checked = load_checked_spec(args.spec)
    spec = checked.spec
    noop_max = spec.run.noop_max
    max_frames = args.max_frames or spec.run.max_frames
    env = make_env(spec.env)
    try:
        agents = {"pct": Agent(checked),
                  "random": RandomAgent(env.action_space.n, args.random_seed)}
        results: dict[str, list[EpisodeResult]] = {name: [] for name in agents}
        for i in range(args.episodes):
            seed = args.seed + i
            for name, agent in agents.items():
                if isinstance(agent, RandomAgent):
                    agent.start(seed)
                result = run_episode(env, agent, seed, noop_max=noop_max,  # type: ignore[arg-type]
                                     max_frames=max_frames)
                results[name].append(result)
                print(f"{name:6s} seed {seed}: score {result.score:g}  frames {result.frames}",
                      flush=True)
    finally:
        env.close()

    table = {name: summary(rs) for name, rs in results.items()}
    print(f"\n{spec.name} ({spec.env.id}, {dict(spec.env.kwargs.model_dump(exclude_none=True))}, "
          f"noop_max {noop_max}), {args.episodes} episodes from seed {args.seed}:")
    print("| agent | mean | stdev | median | min | max | mean frames |")
    print("|---|---|---|---|---|---|---|")
    for name, s in table.items():
        print(f"| {name} | {s['mean']:.1f} | {s['stdev']:.1f} | {s['median']:g} | {s['min']:g} | "
              f"{s['max']:g} | {s['mean_frames']:.0f} |")
    out = args.out or RESULTS / f"vs-random-{spec.name}.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps({
        "spec": args.spec, "env": spec.env.model_dump(exclude_none=True), "noop_max": noop_max,
        "max_frames": max_frames, "episodes": args.episodes, "seed": args.seed,
        "random_seed": args.random_seed, "agents": table,
        "command": " ".join(["python", "benchmarks/vs_random.py", *(argv or sys.argv[1:])]),
        "python": platform.python_version(),
        "when": datetime.now(timezone.utc).isoformat(timespec="seconds"),
    }, indent=2) + "\n")
    print(f"written to {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
