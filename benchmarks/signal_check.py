"""What does the agent's per-step check of its perceiver's signals cost?

Every step :meth:`pct_core.control.agent.Agent.act` sums the declared signals
once (a missing one, a non-number, NaN or an infinity then fails the episode
with one line). This plays ``--frames`` frames of the spec's game with the
agent, keeps the frames, and then times on them:

* ``check``: the check alone (sum of the declared signals and one comparison),
  on the last step's signals, in isolation (min of repeats);
* ``act``: ``Agent.act`` as shipped, and the same without the check (perceive,
  then the hierarchy's step), interleaved, median of ``--repeats`` rounds.

The machine is shared and noisy: compare numbers within one run only.

Usage::

    .venv/bin/python benchmarks/signal_check.py [--spec hierarchies/breakout.yaml]
        [--frames 3000] [--repeats 10]
"""

from __future__ import annotations

import argparse
import statistics
import time
import timeit

from pct_core.control.agent import Agent
from pct_core.play.envs import make_env
from pct_core.spec.check import load_checked_spec


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--spec", default="hierarchies/breakout.yaml")
    parser.add_argument("--frames", type=int, default=3000)
    parser.add_argument("--repeats", type=int, default=10)
    args = parser.parse_args()

    checked = load_checked_spec(args.spec)
    env = make_env(checked.spec.env)
    agent = Agent(checked)
    frame, _ = env.reset(seed=0)
    agent.reset(frame)
    frames = []
    for _ in range(args.frames):
        frames.append(frame)
        frame, _, terminated, truncated, _ = env.step(agent.act(frame))
        if terminated or truncated:
            break
    env.close()

    check_ns = min(timeit.repeat("total = sum(values(signals)); total - total != 0.0",
                                 globals={"values": agent._values, "signals": agent.signals},
                                 number=200_000, repeat=5)) / 200_000 * 1e9

    def unchecked(frame):
        agent.signals = signals = agent.perceiver.perceive(frame)
        return agent.hierarchy.step(signals)

    def us_per_step(act) -> float:
        agent.reset(frames[0])
        start = time.perf_counter()
        for f in frames:
            act(f)
        return (time.perf_counter() - start) / len(frames) * 1e6

    rounds = [(us_per_step(agent.act), us_per_step(unchecked)) for _ in range(args.repeats)]
    checked_us = statistics.median(r[0] for r in rounds)
    unchecked_us = statistics.median(r[1] for r in rounds)
    print(f"{checked.spec.name}: {len(checked.provider.signals)} declared signals, "
          f"{len(frames)} frames x {args.repeats} rounds")
    print(f"check alone: {check_ns:.0f} ns per step")
    print(f"act(): {checked_us:.1f} us per step with the check, {unchecked_us:.1f} without "
          f"({checked_us / unchecked_us - 1:+.1%})")


if __name__ == "__main__":
    main()
