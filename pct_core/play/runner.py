"""Playing episodes on the real emulator and measuring them."""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass
from typing import Any

import gymnasium as gym
import numpy as np

from pct_core.errors import EnvError, EpisodeError, EpisodeTimeoutError
from pct_core.limits import (
    DEFAULT_LIMITS,
    TIMEOUT,
    EpisodeTimeout,
    TimeLimits,
    Watchdog,
    frame_counter,
)
from pct_core.paths import OutputError
from pct_core.play.agent import Agent
from pct_core.play.freeze import FreezeRule
from pct_core.spec.model import RunSpec

StepObserver = Callable[[int, np.ndarray, int, float, dict[str, Any], Agent], None]
"""Called after every agent step with (step, frame acted on, action, reward, info, agent)."""

GAME_OVER, FRAME_CAP, MAX_FRAMES, FROZEN, ERROR = (
    "game_over", "frame_cap", "max_frames", "frozen", "error")
END_REASONS = (GAME_OVER, FRAME_CAP, MAX_FRAMES, FROZEN, ERROR, TIMEOUT)
"""Why an episode ended: the game ended; the environment's frame cap truncated it; our own
``max_frames`` stopped it; the emulator froze (see :mod:`pct_core.play.freeze`); it failed;
a step or the episode passed its time limit (see :mod:`pct_core.limits`)."""


def end_reason(terminated: bool, truncated: bool, frozen: bool = False) -> str:
    """The end reason of an episode that did not fail."""
    if frozen:
        return FROZEN
    if terminated:
        return GAME_OVER
    return FRAME_CAP if truncated else MAX_FRAMES


def describe_end(reason: str) -> str:
    """An end reason for people: ``frame_cap`` -> ``frame cap``."""
    return reason.replace("_", " ")


@dataclass(frozen=True)
class EpisodeResult:
    """What one episode produced."""

    seed: int
    noops: int
    score: float
    frames: int
    """Emulator frames, including the no-op start (frameskip counted)."""
    steps: int
    """Agent steps (environment steps after the no-op start)."""
    lives_lost: int
    terminated: bool
    truncated: bool
    wall_seconds: float
    frozen: bool = False
    """The emulator froze: the episode ended at the freeze, whose reward is not in ``score``."""
    freeze_reward: float = 0.0
    """The reward the freezing step paid (not counted)."""

    @property
    def end_reason(self) -> str:
        return end_reason(self.terminated, self.truncated, self.frozen)

    def as_dict(self) -> dict[str, Any]:
        return {**asdict(self), "end_reason": self.end_reason}


@dataclass(frozen=True)
class EpisodeSettings:
    """Seed, frame cap and no-op start of an episode; ``None`` takes the spec's ``run`` default."""

    seed: int
    max_frames: int | None
    noop_max: int

    @classmethod
    def resolve(cls, run: RunSpec, seed: int | None, max_frames: int | None,
                noop_max: int | None) -> EpisodeSettings:
        return cls(seed=seed if seed is not None else run.seed,
                   max_frames=max_frames or run.max_frames,
                   noop_max=noop_max if noop_max is not None else run.noop_max)


def noop_count(seed: int, noop_max: int) -> int:
    """The number of no-op steps that starts the episode with this seed (0..noop_max)."""
    if noop_max <= 0:
        return 0
    return int(np.random.default_rng([seed, 0x9E3779B9]).integers(0, noop_max + 1))


@dataclass
class PlayState:
    """An episode in progress: what :func:`play` needs to carry on, and what it counted."""

    frame: np.ndarray
    lives: int
    frame_number: int = 0
    score: float = 0.0
    lives_lost: int = 0
    steps: int = 0
    terminated: bool = False
    truncated: bool = False
    frozen: bool = False
    freeze_reward: float = 0.0


def play(env: gym.Env, agent: Agent, state: PlayState, frame_cap: int = -1,
         observer: StepObserver | None = None, freeze: FreezeRule | None = None) -> None:
    """The per-step loop: act on the frame, step the emulator, count reward and lives.

    Runs until game over, truncation, (with ``frame_cap > 0``) the episode's
    emulator frame number reaching ``frame_cap``, or a freeze of the emulator
    (``freeze``, by default the rule for the env's game: see
    :mod:`pct_core.play.freeze`); updates ``state`` in place, also when a step
    raises. The step that shows a freeze ends the episode: its reward is kept
    apart in ``state.freeze_reward``, not counted, and it is not reported to the
    observer. With an ``observer`` every other step is reported to it; without
    one the loop does no extra work per step.
    """
    frame, lives, score, lives_lost, steps = (state.frame, state.lives, state.score,
                                              state.lives_lost, state.steps)
    terminated, truncated = state.terminated, state.truncated
    rule = FreezeRule.for_env(env) if freeze is None else freeze
    max_reward, freeze_frame = rule.max_step_reward, rule.freeze_frame
    cap = frame_cap if frame_cap > 0 else math.inf
    stop_frame = min(cap, freeze_frame)  # one comparison per step for both
    info = None
    step_env = env.step
    act = agent.act
    try:
        while not (terminated or truncated):
            action = act(frame)
            acted_on = frame
            frame, reward, terminated, truncated, info = step_env(action)
            steps += 1
            frame_number = info["episode_frame_number"]
            if reward:
                if abs(reward) > max_reward or frame_number >= freeze_frame:
                    state.frozen, state.freeze_reward = True, float(reward)
                    break
                score += float(reward)
            elif frame_number >= freeze_frame:
                state.frozen = True
                break
            new_lives = info["lives"]
            if new_lives < lives:
                lives_lost += lives - new_lives
            lives = new_lives
            if observer is not None:
                observer(steps, acted_on, action, float(reward), info, agent)
            if frame_number >= stop_frame:
                break
    finally:
        state.frame, state.lives, state.score, state.lives_lost, state.steps = (
            frame, lives, score, lives_lost, steps)
        if state.frozen:  # the freeze ends the episode, whatever the environment said
            terminated = truncated = False
        state.terminated, state.truncated = bool(terminated), bool(truncated)
        if info is not None:
            state.frame_number = int(info["episode_frame_number"])


def run_episode(env: gym.Env, agent: Agent, seed: int, *, noop_max: int = 0,
                max_frames: int | None = None, observer: StepObserver | None = None,
                freeze: FreezeRule | None = None, limits: TimeLimits = DEFAULT_LIMITS,
                heartbeat: Callable[[float], None] | None = None) -> EpisodeResult:
    """Play one episode with ``seed``; stop at game over, truncation, ``max_frames`` or a freeze.

    The same env spec, agent spec and seed give the same result. With an
    ``observer`` every step is reported to it; without one the loop does no
    extra work per step. A step or the whole episode taking longer than
    ``limits`` raises :class:`~pct_core.errors.EpisodeTimeoutError`
    (``heartbeat``: see :class:`~pct_core.limits.Watchdog`).
    """
    start = time.perf_counter()
    state = PlayState(np.zeros(0), 0)
    try:
        with Watchdog(limits, frame_counter(env), heartbeat):
            noops = _play_episode(env, agent, seed, state, noop_max, max_frames, observer,
                                  freeze)
    except EpisodeTimeout as exc:
        raise EpisodeTimeoutError(f"episode with seed {seed} stopped in step {state.steps + 1}: "
                                  f"{exc}") from None
    return EpisodeResult(
        seed=seed, noops=noops, score=state.score, frames=state.frame_number,
        steps=state.steps, lives_lost=state.lives_lost, terminated=state.terminated,
        truncated=state.truncated, wall_seconds=time.perf_counter() - start,
        frozen=state.frozen, freeze_reward=state.freeze_reward,
    )


def _play_episode(env: gym.Env, agent: Agent, seed: int, state: PlayState, noop_max: int,
                  max_frames: int | None, observer: StepObserver | None,
                  freeze: FreezeRule | None) -> int:
    """Reset, the no-op start, then :func:`play` into ``state``; the number of no-ops."""
    try:
        frame, info = env.reset(seed=seed)
    except Exception as exc:
        raise EnvError(f"environment reset failed: {' '.join(str(exc).split())}") from None
    meanings = env.unwrapped.get_action_meanings()
    noop_action = meanings.index("NOOP") if "NOOP" in meanings else 0
    score = 0.0
    terminated = truncated = False
    noops = 0
    for _ in range(noop_count(seed, noop_max)):
        frame, reward, terminated, truncated, info = env.step(noop_action)
        noops += 1
        score += float(reward)
        if terminated or truncated:
            break
        if max_frames is not None and info.get("episode_frame_number", 0) >= max_frames:
            break  # the frame cap holds for the no-op start too
    state.frame, state.lives = frame, info.get("lives", 0)
    state.frame_number, state.score = int(info.get("episode_frame_number", 0)), score
    state.terminated, state.truncated = terminated, truncated
    try:
        agent.reset(frame, seed)
        if not (max_frames is not None and state.frame_number >= max_frames):
            play(env, agent, state, max_frames if max_frames is not None else -1, observer,
                 freeze)
    except (BrokenPipeError, OutputError):  # the observer's reader has gone (``| head``), or
        raise  # its disk is full: the output's failure, not the episode's
    except (Exception, SystemExit) as exc:  # the emulator, a plugin or an observer: one line
        raise EpisodeError(f"episode with seed {seed} failed at step {state.steps}: "
                           f"{type(exc).__name__}: {' '.join(str(exc).split())}") from exc
    return noops
