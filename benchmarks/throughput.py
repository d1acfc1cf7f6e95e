"""Throughput of a whole agent against the bare emulator playing the same game, for any spec.

Usage::

    python benchmarks/throughput.py hierarchies/pong.yaml [--frames 3000] [--rounds 20]

In one run, for the environment the spec describes (same id and kwargs):

* **agent** - the whole agent: the per-step loop of
  :func:`pct_core.play.runner.run_episode` (perceive, control, act, step, reward and
  lives bookkeeping, frame-cap check), run here chunk by chunk on a
  continuing episode; the actions it chooses are recorded;
* **same game** (the honest baseline) - the emulator alone replaying, in its
  own environment (same configuration, same reset seeds), exactly the actions
  the agent chose in that round: the same frames are emulated, no perception
  and no control. After each replayed stretch the replay is checked against
  the agent's game (same reward, same final frame, same RAM) and the number of
  stretches that matched is printed and written: a ratio against a replay that
  drifted would not be the same game;
* **random actions** (the older baseline, kept for comparison) - the emulator
  alone stepped with uniformly random actions from the env's action space. In
  games that a random player loses at once (Kaboom!) it emulates a quieter
  game than the agent plays, so its frames are cheaper and its ratio lower.

All three count emulator frames (``frameskip`` per step). Resets are left out
of the timings (a seeded ALE reset reloads the ROM, ~0.1 s, which would swamp
short chunks); an episode that ends is reset between chunks. They alternate in
many short chunks (the random baseline first or last, alternately; the replay
always right after the agent stretch it replays), so the load of a noisy,
shared machine falls on all alike; the reported ratios are the medians of the
per-round ratios, the rates are medians. Recording the agent's actions adds
one Python call per step (about 0.1 us) to the agent's time: it can only
lower the ratios.

The result is printed and written as JSON to
``benchmarks/results/throughput-<spec name>.json`` (or ``--out``).
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import os
import platform
import statistics
import sys
import time
from dataclasses import dataclass
from datetime import datetime, timezone
from pathlib import Path

import numpy as np
import yaml

from pct_core.binding.check import CheckedSpec, check_spec
from pct_core.binding.envs import describe_env, make_env
from pct_core.errors import SpecError
from pct_core.evaluation.plan import make_plan
from pct_core.play.agent import Agent
from pct_core.play.runner import PlayState, play
from pct_core.plugins.registry import load_plugins
from pct_core.spec.load import load_spec

RESULTS = Path(__file__).resolve().parent / "results"


def load_with_params(path: str, overrides: list[str]) -> CheckedSpec:
    """The checked spec at ``path`` with perception params set by ``NAME=VALUE`` strings (the
    value read as YAML: ``detector=numba``, ``band=6``), to time a variant without a new file."""
    loaded = load_spec(path)
    params = dict(loaded.spec.perception.params)
    for item in overrides:
        name, sep, value = item.partition("=")
        if not sep or not name:
            raise SystemExit(f"--param {item!r}: expected NAME=VALUE, e.g. detector=numba")
        params[name] = yaml.safe_load(value)
    perception = loaded.spec.perception.model_copy(update={"params": params})
    spec = loaded.spec.model_copy(update={"perception": perception})
    return check_spec(dataclasses.replace(loaded, spec=spec), load_plugins())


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


@dataclass
class Stretch:
    """A stretch of the agent's play without a reset: what the replay must reproduce."""

    actions: list[int]
    reward: float
    frame: np.ndarray
    """The last observation of the stretch."""
    ram: np.ndarray
    next_seed: int | None
    """The reset seed of the episode that follows, if the stretch ended its episode."""


class Recording:
    """An agent whose ``act`` also records each action (what :func:`play` calls)."""

    def __init__(self, agent: Agent) -> None:
        self.actions: list[int] = []
        act, append = agent.act, self.actions.append

        def act_and_record(frame: np.ndarray) -> int:
            action = act(frame)
            append(action)
            return action

        self.act = act_and_record


class Looped:
    """The agent, stepped exactly as :func:`pct_core.play.runner.run_episode` steps it."""

    def __init__(self, env, agent: Agent, seed: int) -> None:
        self.env, self.agent, self.seed = env, agent, seed
        self.recording = Recording(agent)
        self.stretches: list[Stretch] = []
        self._new_episode()

    def _new_episode(self) -> None:
        self.frame, info = self.env.reset(seed=self.seed)
        self.lives = info.get("lives", 0)
        self.agent.reset(self.frame)
        self.seed += 1

    def rate(self, frames: int) -> float:
        """Emulator frames per second over ``frames`` frames of play (resets not timed); the
        stretches played are in :attr:`stretches` (replaced at each call)."""
        self.stretches = []
        done, seconds = 0, 0.0
        while done < frames:
            d, s = self._chunk(frames - done)
            done, seconds = done + d, seconds + s
        return done / seconds

    def _chunk(self, frames: int) -> tuple[int, float]:
        first = self.env.unwrapped.ale.getEpisodeFrameNumber()
        state = PlayState(self.frame, self.lives, first)
        actions = self.recording.actions
        actions.clear()
        start = time.perf_counter()
        play(self.env, self.recording, state, frame_cap=first + frames)  # run_episode's own loop
        seconds = time.perf_counter() - start
        self.frame, self.lives = state.frame, state.lives
        ended = state.terminated or state.truncated
        self.stretches.append(Stretch(list(actions), state.score + state.freeze_reward,
                                      state.frame.copy(), self.env.unwrapped.ale.getRAM().copy(),
                                      self.seed if ended else None))
        if ended:
            self._new_episode()
        return state.frame_number - first, seconds


class Replay:
    """The emulator alone replaying the agent's actions: the same game, frame for frame."""

    def __init__(self, env, frameskip: int, seed: int) -> None:
        self.env, self.frameskip = env, frameskip
        env.reset(seed=seed)
        self.stretches = self.identical = 0

    def rate(self, stretches: list[Stretch]) -> float:
        """Emulator frames per second replaying ``stretches`` (resets and checks not timed);
        counts the stretches whose reward, last frame and RAM match the agent's."""
        env, step = self.env, self.env.step
        seconds, steps = 0.0, 0
        for stretch in stretches:
            actions = stretch.actions
            reward, frame = 0.0, None
            start = time.perf_counter()
            for action in actions:
                frame, r, _, _, _ = step(action)
                reward += r
            seconds += time.perf_counter() - start
            steps += len(actions)
            self.stretches += 1
            self.identical += (reward == stretch.reward and frame is not None
                               and np.array_equal(frame, stretch.frame)
                               and np.array_equal(env.unwrapped.ale.getRAM(), stretch.ram))
            if stretch.next_seed is not None:
                env.reset(seed=stretch.next_seed)
        return steps * self.frameskip / seconds


def param_suffix(overrides: list[str]) -> str:
    """``["detector=numba"]`` -> ``"-detector-numba"``: result files of variants apart."""
    return "".join("-" + item.replace("=", "-") for item in overrides)


def measure(spec_path: str, *, frames: int = 3000, rounds: int = 20, seed: int = 0,
            params: list[str] | None = None, verbose: bool = True,
            protocol: str | None = None) -> dict:
    """Measure one spec (see the module docstring); the result as written to JSON.

    With ``protocol`` (``paper``, ``machado``) the spec plays in that protocol's environment,
    as ``pct eval --protocol`` plays it, and the bare emulator is that environment too.
    """
    params = list(params or [])
    if protocol is not None:
        if params:
            raise SystemExit("--param and a protocol together are not supported")
        _, checked = make_plan(spec_path, protocol)
    else:
        checked = load_with_params(spec_path, params)
    spec = checked.spec
    env = make_env(spec.env)
    frameskip = describe_env(env, spec.env.id).frameskip
    agent = Agent(checked)
    # Separate environments (same spec) so that each keeps its own episode going.
    bare_env, replay_env = make_env(spec.env), make_env(spec.env)
    bare_runner, agent_runner = Bare(bare_env, frameskip, seed), Looped(env, agent, seed)
    replay_runner = Replay(replay_env, frameskip, seed)
    bare_runner.rate(2000)  # warm-up: caches, the perceiver's first frames
    agent_runner.rate(2000)
    replay_runner.rate(agent_runner.stretches)  # keeps the replay in step with the agent
    bare, full, same, ratios, same_ratios = [], [], [], [], []
    for r in range(rounds):
        if r % 2:
            a = agent_runner.rate(frames)
            g = replay_runner.rate(agent_runner.stretches)
            b = bare_runner.rate(frames)
        else:
            b = bare_runner.rate(frames)
            a = agent_runner.rate(frames)
            g = replay_runner.rate(agent_runner.stretches)
        bare.append(b)
        full.append(a)
        same.append(g)
        ratios.append(a / b)
        same_ratios.append(a / g)
        if verbose:
            print(f"round {r + 1}: agent {a:8.0f} frames/s  same game {g:8.0f} frames/s "
                  f"(ratio {a / g:.3f})  random actions {b:8.0f} frames/s (ratio {a / b:.3f})",
                  flush=True)
    env.close()
    bare_env.close()
    replay_env.close()
    identical, stretches = replay_runner.identical, replay_runner.stretches
    result = {
        "spec": str(spec_path),
        "protocol": protocol,
        "name": spec.name,
        "env_id": spec.env.id,
        "env_kwargs": spec.env.kwargs.model_dump(exclude_none=True),
        "frameskip": frameskip,
        "frames_per_measurement": frames,
        "rounds": rounds,
        "perception_params_set": params,
        "agent_frames_per_s": round(statistics.median(full), 1),
        "agent_us_per_frame": round(1e6 / statistics.median(full), 2),
        "same_game_frames_per_s": round(statistics.median(same), 1),
        "same_game_us_per_frame": round(1e6 / statistics.median(same), 2),
        "ratio_same_game": round(statistics.median(same_ratios), 4),
        "ratios_same_game": [round(x, 4) for x in same_ratios],
        "same_game_stretches": stretches,
        "same_game_stretches_identical": identical,
        "random_actions_frames_per_s": round(statistics.median(bare), 1),
        "random_actions_us_per_frame": round(1e6 / statistics.median(bare), 2),
        "ratio_random_actions": round(statistics.median(ratios), 4),
        "ratios_random_actions": [round(x, 4) for x in ratios],
        "python": sys.version.split()[0],
        "machine": platform.machine(),
        "load_average": [round(x, 2) for x in os.getloadavg()],
        "when": datetime.now(timezone.utc).isoformat(timespec="seconds"),
    }
    return result


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("spec", help="hierarchy YAML file")
    parser.add_argument("--frames", type=int, default=3000,
                        help="emulator frames per measurement and round (default 3000)")
    parser.add_argument("--rounds", type=int, default=20,
                        help="alternating bare/agent rounds (default 20)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--param", action="append", default=[], metavar="NAME=VALUE",
                        help="set a perception param (repeatable), e.g. detector=numba")
    parser.add_argument("--out", type=Path, help="JSON result file "
                        "(default benchmarks/results/throughput-<spec name>[-<params>].json)")
    args = parser.parse_args(argv)
    try:
        result = measure(args.spec, frames=args.frames, rounds=args.rounds, seed=args.seed,
                         params=args.param)
    except SpecError as exc:  # e.g. a --param the perception does not have: its one line
        print(f"throughput.py: error: {exc}", file=sys.stderr)
        return 2
    spec_name = result["name"]
    identical, stretches = result["same_game_stretches_identical"], result["same_game_stretches"]
    print(f"{spec_name}: agent {result['agent_frames_per_s']:.0f} frames/s "
          f"({result['agent_us_per_frame']} us/frame); same game replayed "
          f"{result['same_game_frames_per_s']:.0f} frames/s ({result['same_game_us_per_frame']} "
          f"us/frame), ratio {result['ratio_same_game']:.3f}; random actions "
          f"{result['random_actions_frames_per_s']:.0f} frames/s "
          f"({result['random_actions_us_per_frame']} us/frame), ratio "
          f"{result['ratio_random_actions']:.3f}")
    verdict = "the same game" if identical == stretches else "NOT the same game"
    print(f"replay check: {identical} of {stretches} replayed stretches gave the agent's reward, "
          f"last frame and RAM ({verdict}); load average {result['load_average']}")
    out = args.out or RESULTS / f"throughput-{spec_name}{param_suffix(args.param)}.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(result, indent=2) + "\n", encoding="utf-8")
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
