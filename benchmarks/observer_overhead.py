"""Does observing cost the untraced path anything?

Plays the same episode (same spec, seed and frame cap, so the same steps)
with ``run_episode``:

* ``none``: ``observer=None``, what ``pct run`` and ``pct eval`` do;
* ``noop``: an observer that does nothing (the cost of the call itself);
* ``trace``: the ``pct trace`` observer writing its CSV to an in-memory buffer;
* ``record``: the ``pct record`` renderer without the encoder (frames drawn,
  not written), when ``--record`` is given.

and reports microseconds per agent step (median of interleaved repeats; the
machine is shared and noisy, so compare numbers within one run only). It also
times the one per-step check that the untraced loop keeps,
``if observer is not None``, in isolation.

Usage::

    .venv/bin/python benchmarks/observer_overhead.py [--spec hierarchies/breakout.yaml]
        [--frames 5000] [--repeats 5] [--record]
"""

from __future__ import annotations

import argparse
import io
import statistics
import timeit

from pct_core.binding.check import load_checked_spec
from pct_core.binding.envs import make_env
from pct_core.observe.trace import TraceWriter
from pct_core.observe.video import FrameRenderer
from pct_core.play.agent import Agent
from pct_core.play.runner import run_episode


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--spec", default="hierarchies/breakout.yaml")
    parser.add_argument("--frames", type=int, default=5000)
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--record", action="store_true", help="also time the video renderer")
    args = parser.parse_args()

    checked = load_checked_spec(args.spec)
    env = make_env(checked.spec.env)
    agent = Agent(checked)
    meanings = checked.env_info.action_meanings

    def noop(*_):
        return None

    def make_observer(kind):
        if kind == "none":
            return None
        if kind == "noop":
            return noop
        if kind == "trace":
            return TraceWriter(io.StringIO(), agent, meanings)
        renderer = FrameRenderer(agent, meanings, checked.env_info.obs_shape)
        return lambda step, frame, action, reward, info, _agent: renderer.render(
            step, frame, action, reward, info)

    kinds = ["none", "noop", "trace"] + (["record"] if args.record else [])
    times: dict[str, list[float]] = {k: [] for k in kinds}
    steps: dict[str, set[int]] = {k: set() for k in kinds}
    scores: dict[str, set[float]] = {k: set() for k in kinds}
    run_episode(env, agent, args.seed, max_frames=min(args.frames, 1000))  # warm up
    for _ in range(args.repeats):
        for kind in kinds:
            result = run_episode(env, agent, args.seed, max_frames=args.frames,
                                 observer=make_observer(kind))
            times[kind].append(result.wall_seconds / result.steps * 1e6)
            steps[kind].add(result.steps)
            scores[kind].add(result.score)
    env.close()

    check = min(timeit.repeat("observer is not None", globals={"observer": None},
                              number=1_000_000, repeat=5)) * 1e3  # ns per check
    base = statistics.median(times["none"])
    print(f"{checked.spec.name}: {args.frames} frames x {args.repeats} repeats, seed {args.seed}")
    print(f"{'observer':8s} {'us/step':>9s} {'min':>8s} {'vs none':>8s}  steps  score")
    for kind in kinds:
        median = statistics.median(times[kind])
        print(f"{kind:8s} {median:9.1f} {min(times[kind]):8.1f} {median / base - 1:+8.1%}  "
              f"{'/'.join(map(str, sorted(steps[kind])))}  "
              f"{'/'.join(f'{s:g}' for s in sorted(scores[kind]))}")
    print(f"the untraced loop's one per-step check, 'observer is not None': {check:.1f} ns "
          f"= {check / 1e3 / base:.4%} of a step")


if __name__ == "__main__":
    main()
