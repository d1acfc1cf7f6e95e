"""What starting an episode costs: ``reset(seed=s)`` of ale-py (a ROM load each time) against
pctagent's environments (the state a load leaves, restored: ``pct_core/binding/seeded_reset.py``),
and making an environment anew against taking a closed one from a command's pool
(``pct_core/binding/env_pool.py``). Medians over N seeds, in one process, each side checked to
reach the same emulator state.

    python benchmarks/episode_start.py [--env ALE/Breakout-v5] [--seeds 20]
"""

from __future__ import annotations

import argparse
import json
import statistics
import time
from pathlib import Path

import gymnasium as gym

from pct_core.binding.env_pool import pooled_envs
from pct_core.binding.envs import make_env, register_ale
from pct_core.spec.model import EnvSpec

ROOT = Path(__file__).resolve().parents[1]


def _seconds(action) -> float:
    start = time.perf_counter()
    action()
    return time.perf_counter() - start


def _state(env: gym.Env) -> bytes:
    return bytes(env.unwrapped.ale.cloneState(include_rng=True).serialize())


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--env", default="ALE/Breakout-v5")
    parser.add_argument("--seeds", type=int, default=20)
    parser.add_argument("--out", type=Path,
                        default=ROOT / "benchmarks" / "results" / "episode-start.json")
    args = parser.parse_args()
    register_ale()
    spec = EnvSpec(id=args.env)
    plain = gym.make(args.env, disable_env_checker=True)
    ours = make_env(spec)
    reset_plain, reset_ours = [], []
    for seed in range(args.seeds):
        reset_plain.append(_seconds(lambda: plain.reset(seed=seed)))
        reset_ours.append(_seconds(lambda: ours.reset(seed=seed)))
        if _state(plain) != _state(ours):
            raise SystemExit(f"seed {seed}: the two resets left different emulator states")
    with pooled_envs():
        start = time.perf_counter()
        make_env(spec).close()  # a new environment: its ROM is loaded
        made = time.perf_counter() - start
        pooled = []
        for _ in range(args.seeds):  # the same one again, from the pool
            start = time.perf_counter()
            env = make_env(spec)
            pooled.append(time.perf_counter() - start)
            env.close()
    result = {
        "env": args.env, "seeds": args.seeds,
        "reset_seconds_ale_py": statistics.median(reset_plain),
        "reset_seconds_pctagent": statistics.median(reset_ours),
        "make_seconds_new": made,
        "make_seconds_from_pool": statistics.median(pooled),
    }
    print(f"{args.env}, medians over {args.seeds} seeds:")
    print(f"  reset(seed=s): ale-py {result['reset_seconds_ale_py'] * 1000:.1f} ms, "
          f"pctagent {result['reset_seconds_pctagent'] * 1000:.1f} ms (the same states)")
    print(f"  make_env: new {result['make_seconds_new'] * 1000:.1f} ms, from a command's pool "
          f"{result['make_seconds_from_pool'] * 1000:.2f} ms")
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(result, indent=2) + "\n", encoding="utf-8")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
