"""The random agent on a spec's environment: the baseline a new game's score is compared with.

Usage::

    python benchmarks/random_agent.py hierarchies/lostluggage-objects.yaml --episodes 10 --seed 0

Plays ``--episodes`` episodes of exactly the environment the spec names (its id and kwargs, as
``pct eval --protocol spec`` does; no no-op start), choosing every action uniformly from the
environment's action set. Episode ``i`` resets the emulator with seed ``S + i`` and draws its
actions from a generator seeded with ``(S, i)``, so the same command gives the same scores.
Prints each episode and the mean, and writes them as JSON to
``benchmarks/results/random-<spec name>.json`` (or ``--out``).
"""

from __future__ import annotations

import argparse
import json
import statistics
from pathlib import Path

import numpy as np

from pct_core.play.envs import make_env
from pct_core.spec.load import load_spec

RESULTS = Path(__file__).resolve().parent / "results"


def random_episode(env, seed: int, episode: int, max_frames: int | None) -> tuple[float, int]:
    """(score, emulator frames) of one episode of uniformly random actions."""
    env.reset(seed=seed + episode)
    rng = np.random.default_rng([seed, episode])
    score, frames = 0.0, 0
    n = env.action_space.n
    while True:
        _, reward, terminated, truncated, info = env.step(int(rng.integers(n)))
        score += float(reward)
        frames = int(info.get("episode_frame_number", frames + 1))
        if terminated or truncated or (max_frames and frames >= max_frames):
            return score, frames


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("spec", help="hierarchy YAML file (only its env is used)")
    parser.add_argument("--episodes", type=int, default=10)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--max-frames", type=int, default=None)
    parser.add_argument("--out", type=Path)
    args = parser.parse_args(argv)
    spec = load_spec(args.spec).spec
    env = make_env(spec.env)
    scores = []
    for i in range(args.episodes):
        score, frames = random_episode(env, args.seed, i, args.max_frames)
        scores.append(score)
        print(f"episode {i + 1} (seed {args.seed + i}): score {score:g}  frames {frames}", flush=True)
    env.close()
    mean = statistics.fmean(scores)
    print(f"random agent on {spec.env.id}: mean {mean:.2f} over {len(scores)} episodes")
    out = args.out or RESULTS / f"random-{spec.name}.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps({"spec": str(args.spec), "env_id": spec.env.id,
                               "env_kwargs": spec.env.kwargs.model_dump(exclude_none=True),
                               "episodes": len(scores), "seed": args.seed, "mean": mean,
                               "scores": scores}, indent=2) + "\n", encoding="utf-8")
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
