"""Throughput of a whole agent against the bare emulator, for any hierarchy spec.

Usage::

    python benchmarks/throughput.py hierarchies/pong.yaml [--frames 3000] [--rounds 20]

In one run, for the environment the spec describes (same id and kwargs):

* **bare** - the emulator alone: ``env.step`` with uniformly random actions
  from the env's action space, no perception and no control;
* **agent** - the whole agent: the per-step loop of
  :func:`pct_core.play.runner.run_episode` (perceive, control, act, step, reward and
  lives bookkeeping, frame-cap check), run here chunk by chunk on a
  continuing episode.

Both count emulator frames (``frameskip`` per step). Resets are left out of
both timings (a seeded ALE reset reloads the ROM, ~0.1 s, which would swamp
short chunks); an episode that ends is reset between chunks. The two
alternate in many short chunks (their order swapped every round), so the load
of a noisy, shared machine falls on both alike; the reported ratio is the
median of the per-round ratios, the rates are medians.

The result is printed and written as JSON to
``benchmarks/results/throughput-<spec name>.json`` (or ``--out``).
"""

from __future__ import annotations

import argparse
import json
import platform
import statistics
import sys
import time
from datetime import datetime, timezone
from pathlib import Path

import numpy as np

from pct_core.control.agent import Agent
from pct_core.play.envs import describe_env, make_env
from pct_core.play.runner import PlayState, play
from pct_core.spec.check import load_checked_spec

RESULTS = Path(__file__).resolve().parent / "results"


class Bare:
    """The emulator alone, stepped with random actions, episode after episode."""

    def __init__(self, env, frameskip: int, seed: int) -> None:
        self.env, self.frameskip = env, frameskip
        self.rng = np.random.default_rng(seed)
        self.seed = seed
        env.reset(seed=seed)

    def rate(self, frames: int) -> float:
        """Emulator frames per second over ``frames`` frames (resets not timed)."""
        env = self.env
        steps = max(1, frames // self.frameskip)
        actions = self.rng.integers(0, env.action_space.n, size=steps).tolist()
        step = env.step
        seconds, i = 0.0, 0
        while i < steps:
            start = time.perf_counter()
            for action in actions[i:]:
                i += 1
                _, _, terminated, truncated, _ = step(action)
                if terminated or truncated:
                    break
            seconds += time.perf_counter() - start
            if terminated or truncated:
                self.seed += 1
                env.reset(seed=self.seed)
        return steps * self.frameskip / seconds


class Looped:
    """The agent, stepped exactly as :func:`pct_core.play.runner.run_episode` steps it."""

    def __init__(self, env, agent: Agent, seed: int) -> None:
        self.env, self.agent, self.seed = env, agent, seed
        self._new_episode()

    def _new_episode(self) -> None:
        self.frame, info = self.env.reset(seed=self.seed)
        self.lives = info.get("lives", 0)
        self.agent.reset(self.frame)
        self.seed += 1

    def rate(self, frames: int) -> float:
        """Emulator frames per second over ``frames`` frames of play (resets not timed)."""
        done, seconds = 0, 0.0
        while done < frames:
            d, s = self._chunk(frames - done)
            done, seconds = done + d, seconds + s
        return done / seconds

    def _chunk(self, frames: int) -> tuple[int, float]:
        first = self.env.unwrapped.ale.getEpisodeFrameNumber()
        state = PlayState(self.frame, self.lives, first)
        start = time.perf_counter()
        play(self.env, self.agent, state, frame_cap=first + frames)  # run_episode's own loop
        seconds = time.perf_counter() - start
        self.frame, self.lives = state.frame, state.lives
        if state.terminated or state.truncated:
            self._new_episode()
        return state.frame_number - first, seconds


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("spec", help="hierarchy YAML file")
    parser.add_argument("--frames", type=int, default=3000,
                        help="emulator frames per measurement and round (default 3000)")
    parser.add_argument("--rounds", type=int, default=20,
                        help="alternating bare/agent rounds (default 20)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", type=Path, help="JSON result file "
                        "(default benchmarks/results/throughput-<spec name>.json)")
    args = parser.parse_args(argv)

    checked = load_checked_spec(args.spec)
    spec = checked.spec
    env = make_env(spec.env)
    frameskip = describe_env(env, spec.env.id).frameskip
    agent = Agent(checked)
    # Separate environments (same spec) so that each keeps its own episode going.
    bare_env = make_env(spec.env)
    bare_runner, agent_runner = Bare(bare_env, frameskip, args.seed), Looped(env, agent, args.seed)
    bare_runner.rate(2000)  # warm-up: caches, the perceiver's first frames
    agent_runner.rate(2000)
    bare, full, ratios = [], [], []
    for r in range(args.rounds):
        if r % 2:
            a = agent_runner.rate(args.frames)
            b = bare_runner.rate(args.frames)
        else:
            b = bare_runner.rate(args.frames)
            a = agent_runner.rate(args.frames)
        bare.append(b)
        full.append(a)
        ratios.append(a / b)
        print(f"round {r + 1}: bare {b:8.0f} frames/s  agent {a:8.0f} frames/s  "
              f"ratio {a / b:.3f}", flush=True)
    env.close()
    bare_env.close()
    result = {
        "spec": str(args.spec),
        "name": spec.name,
        "env_id": spec.env.id,
        "env_kwargs": spec.env.kwargs.model_dump(exclude_none=True),
        "frameskip": frameskip,
        "frames_per_measurement": args.frames,
        "rounds": args.rounds,
        "bare_frames_per_s": round(statistics.median(bare), 1),
        "agent_frames_per_s": round(statistics.median(full), 1),
        "ratio": round(statistics.median(ratios), 4),
        "ratios": [round(x, 4) for x in ratios],
        "bare_us_per_frame": round(1e6 / statistics.median(bare), 2),
        "agent_us_per_frame": round(1e6 / statistics.median(full), 2),
        "python": sys.version.split()[0],
        "machine": platform.machine(),
        "when": datetime.now(timezone.utc).isoformat(timespec="seconds"),
    }
    print(f"{spec.name}: bare {result['bare_frames_per_s']:.0f} frames/s "
          f"({result['bare_us_per_frame']} us/frame), agent {result['agent_frames_per_s']:.0f} "
          f"frames/s ({result['agent_us_per_frame']} us/frame), ratio {result['ratio']:.3f}")
    out = args.out or RESULTS / f"throughput-{spec.name}.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(result, indent=2) + "\n", encoding="utf-8")
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
