"""How fast is the Breakout perceiver, compared with the bare emulator?

Steps the real emulator (gymnasium + ale-py) for each environment id and
observation type, and reports:

* ``perceive us/step``: microseconds per ``perceive()`` call, timed inline
  right after each ``env.step`` (the frame is hot in the cache, as in a real
  run), with a simple closed-loop policy on the perceiver's own signals (FIRE
  when ``ball_absent``, else move the paddle towards ``landing_x``) so the
  ball stays in play and every code path (ball among the bricks, above them,
  the brick model rebuilds) is exercised;
* ``bare us/step``: microseconds per ``env.step`` replaying the same actions
  with no perception at all (same seed: the same game);
* ``(by CPU time)``: the perceiver's cost again, as the difference in thread
  CPU time between the two loops (insensitive to other processes stealing
  the CPU; includes the few-operation policy);
* ``us/frame``: perceive per emulator frame (divided by the frameskip);
* ``ratio``: bare / (bare + perceive), the fraction of the bare emulator's
  fps left if perception were the agent's only cost.

The machine is noisy: runs are repeated and the median is reported. Compare
numbers only within one run.

Usage::

    PYTHONPATH=.:plugins python benchmarks/perception_speed.py [--frames 20000] [--repeats 3]

**Any plugin** (``SPEC`` given): the per-frame cost of the perceiver a hierarchy
names, with that hierarchy playing (its agent chooses the actions)::

    python benchmarks/perception_speed.py hierarchies/kaboom-objects.yaml [--frames 20000]

prints microseconds per ``perceive()``, per look-ahead (the spec's ``lookahead:``
forward models, if any), per control step (the hierarchy and the actuator) and
per ``env.step`` of the same run, and the fraction of the bare emulator's frame
rate left, ``step / (step + perceive + look-ahead + control)``; written
as JSON to ``benchmarks/results/perception-<spec name>.json``.
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

import gymnasium as gym
from pct_breakout.perception import BreakoutParams, BreakoutPerceiver

from pct_core.api import EnvInfo

ENV_IDS = ("BreakoutNoFrameskip-v4", "ALE/Breakout-v5")
OBS_TYPES = ("rgb", "grayscale")


def make(env_id: str, obs_type: str) -> tuple[gym.Env, EnvInfo]:
    import ale_py

    gym.register_envs(ale_py)
    env = gym.make(env_id, obs_type=obs_type)
    unwrapped = env.unwrapped
    info = EnvInfo(env_id, tuple(env.observation_space.shape), obs_type,
                   int(unwrapped._frameskip), tuple(unwrapped.get_action_meanings()))
    return env, info


def closed_loop(env: gym.Env, info: EnvInfo, steps: int, seed: int) -> dict:
    """Play with the perceiver; time perceive() inline. Returns timings and the actions taken."""
    perceiver = BreakoutPerceiver(BreakoutParams(), info)
    obs, _ = env.reset(seed=seed)
    perceiver.reset(obs)
    step, perceive, clock = env.step, perceiver.perceive, time.perf_counter
    fire, right, left, noop = (info.action_meanings.index(m) for m in ("FIRE", "RIGHT", "LEFT", "NOOP"))
    t_perceive = 0.0
    action = fire
    actions: list[int] = []
    present = inside = 0
    cpu0 = time.thread_time()
    for _ in range(steps):
        actions.append(action)
        obs, _, term, trunc, _ = step(action)
        t1 = clock()
        s = perceive(obs)
        t_perceive += clock() - t1
        present += s["ball_present"] > 0.5
        inside += s["ball_present"] > 0.5 and s["ball_y"] < 93
        if term or trunc:
            obs, _ = env.reset()
            perceiver.reset(obs)
            action = fire
        elif s["ball_absent"] > 0.5:
            action = fire
        else:
            dx = s["landing_x"] - s["paddle_x"]
            action = right if dx > 3 else left if dx < -3 else noop
    cpu = time.thread_time() - cpu0
    return {"perceive_us": t_perceive / steps * 1e6, "cpu_us": cpu / steps * 1e6,
            "actions": actions, "present": present / steps, "inside": inside / steps}


def bare(env: gym.Env, actions: list[int], seed: int) -> tuple[float, float]:
    """(wall us, CPU us) per env.step replaying the same actions, no perception."""
    env.reset(seed=seed)
    step = env.step
    t0, cpu0 = time.perf_counter(), time.thread_time()
    for a in actions:
        _, _, term, trunc, _ = step(a)
        if term or trunc:
            env.reset()
    n = len(actions)
    return (time.perf_counter() - t0) / n * 1e6, (time.thread_time() - cpu0) / n * 1e6


def spec_speed(spec_path: str, frames: int, repeats: int, seed: int,
               overrides: list[str] = ()) -> dict:
    """Time any spec's perceiver, control step and env.step inline while its agent plays."""
    from throughput import load_with_params

    from pct_core.play.agent import Agent
    from pct_core.binding.envs import make_env

    checked = load_with_params(spec_path, list(overrides))
    env = make_env(checked.spec.env)
    agent = Agent(checked)
    perceive, control, clock = agent.perceiver.perceive, agent.hierarchy.step, time.perf_counter
    by_position = agent.hierarchy.signal_layout is not None
    if by_position:  # a perceiver stepped by position, as act() does
        perceive, control = agent.perceiver.perceive_values, agent.hierarchy.step_values
    look = agent._look if agent._lookaheads else None  # the spec's look-ahead, as act() runs it
    names = agent._look_names if look is not None else ()
    steps = max(1, frames // checked.env_info.frameskip)
    runs = []
    for r in range(repeats):
        obs, _ = env.reset(seed=seed + r)
        agent.reset(obs)
        t_perceive = t_look = t_control = t_step = 0.0
        for _ in range(steps):
            t0 = clock()
            signals = perceive(obs)
            t1 = clock()
            if look is not None:
                scores = look()
                signals = [*signals, *scores] if by_position else {**signals,
                                                                   **dict(zip(names, scores))}
            t2 = clock()
            action = control(signals)
            t3 = clock()
            obs, _, terminated, truncated, _ = env.step(action)
            t4 = clock()
            t_perceive, t_look = t_perceive + t1 - t0, t_look + t2 - t1
            t_control, t_step = t_control + t3 - t2, t_step + t4 - t3
            if terminated or truncated:
                obs, _ = env.reset()
                agent.reset(obs)
        runs.append((t_perceive / steps * 1e6, t_look / steps * 1e6, t_control / steps * 1e6,
                     t_step / steps * 1e6))
    env.close()
    p, la, c, b = (statistics.median(v) for v in zip(*runs))
    return {"spec": spec_path, "name": checked.spec.name, "env_id": checked.spec.env.id,
            "plugin": checked.provider.name, "frameskip": checked.env_info.frameskip,
            "perception_params_set": list(overrides), "steps": steps, "repeats": repeats, "perceive_us_per_step": round(p, 2),
            "lookahead_us_per_step": round(la, 2), "control_us_per_step": round(c, 2),
            "env_step_us": round(b, 2), "ratio": round(b / (b + p + la + c), 4),
            "load_average": [round(x, 2) for x in os.getloadavg()]}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("spec", nargs="?", help="time this hierarchy's perceiver (any plugin) "
                        "instead of the built-in Breakout perceiver")
    parser.add_argument("--frames", type=int, default=20000, help="emulator frames per measurement")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--param", action="append", default=[], metavar="NAME=VALUE",
                        help="with SPEC: set a perception param (repeatable), e.g. detector=numba")
    parser.add_argument("--out", help="with SPEC: the JSON file (default "
                        "benchmarks/results/perception-<spec name>[-<params>].json)")
    args = parser.parse_args()
    if args.spec:
        import json
        from pathlib import Path

        from throughput import param_suffix

        result = spec_speed(args.spec, args.frames, args.repeats, args.seed, args.param)
        print(f"{result['name']} (perception '{result['plugin']}', {result['env_id']}): "
              f"perceive {result['perceive_us_per_step']} us/step, look-ahead "
              f"{result['lookahead_us_per_step']} us/step, control "
              f"{result['control_us_per_step']} us/step, env.step {result['env_step_us']} us; "
              f"ratio {result['ratio']:.3f} of the bare emulator's frame rate; load average "
              f"{result['load_average']}")
        out = Path(args.out) if args.out else (
            Path(__file__).resolve().parent / "results"
            / f"perception-{result['name']}{param_suffix(args.param)}.json")
        out.parent.mkdir(parents=True, exist_ok=True)
        out.write_text(json.dumps(result, indent=2) + "\n", encoding="utf-8")
        print(f"wrote {out}")
        return

    print(f"{'env id':24s} {'obs':9s} {'bare us/step':>12s} {'perceive us/step':>16s} "
          f"{'(by CPU time)':>13s} {'us/frame':>9s} {'ratio':>6s}  ball seen / among bricks")
    for env_id in ENV_IDS:
        for obs_type in OBS_TYPES:
            env, info = make(env_id, obs_type)
            steps = max(1, args.frames // info.frameskip)
            bare_wall, perc, perc_cpu = [], [], []
            run: dict = {}
            for r in range(args.repeats):
                run = closed_loop(env, info, steps, args.seed + r)
                wall, cpu = bare(env, run["actions"], args.seed + r)
                bare_wall.append(wall)
                perc.append(run["perceive_us"])
                perc_cpu.append(run["cpu_us"] - cpu)
            b, p, pc = (statistics.median(v) for v in (bare_wall, perc, perc_cpu))
            fs = info.frameskip
            print(f"{env_id:24s} {obs_type:9s} {b:12.1f} {p:16.2f} {pc:13.2f} {p / fs:9.2f} "
                  f"{b / (b + p):6.3f}  {run['present']:.2f} / {run['inside']:.2f}")
            env.close()


if __name__ == "__main__":
    main()
