"""The scripted run of ``pct explore``: no-ops, then each action pressed and released.

The run is played twice on the real emulator, with the same seed and actions
(the game is deterministic without sticky actions): once with RGB and once
with grayscale observations, so that every RGB colour can be given the gray
level the ALE draws it with (a spec may use either observation type).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from pct_core.binding.envs import make_env
from pct_core.errors import EnvError, UsageError
from pct_core.spec.model import EnvKwargs, EnvSpec


@dataclass(frozen=True)
class Window:
    """Frames ``start .. start+press-1`` show the effect of pressing ``action``; then it is released."""

    action: str
    start: int
    """Index of the first frame produced by a press (frame ``i`` is the observation after step ``i``)."""
    press: int
    release: int

    @property
    def end(self) -> int:
        """One past the last frame of the release."""
        return self.start + self.press + self.release


@dataclass(frozen=True)
class ScriptedRun:
    """What the scripted run saw: every frame, and which action was pressed when."""

    env_id: str
    frameskip: int
    action_meanings: tuple[str, ...]
    rgb: np.ndarray
    """``(frames, H, W, 3)``: frame 0 is the reset observation, frame ``i`` the one after step ``i``."""
    gray: np.ndarray
    """``(frames, H, W)``, the same frames in grayscale."""
    actions: tuple[str, ...]
    """``actions[i - 1]`` is the action of step ``i``."""
    noops: int
    windows: tuple[Window, ...]
    rewards: float


def script_actions(meanings: tuple[str, ...], noops: int, press: int,
                   release: int) -> tuple[list[str], list[Window]]:
    """The action of every step: ``noops`` NOOPs, then each other action pressed and released."""
    neutral = "NOOP" if "NOOP" in meanings else meanings[0]
    steps = [neutral] * noops
    windows = []
    for meaning in meanings:
        if meaning == neutral:
            continue
        windows.append(Window(meaning, len(steps) + 1, press, release))
        steps += [meaning] * press + [neutral] * release
    return steps, windows


def run_script(env_id: str, *, noops: int = 60, press: int = 12, release: int = 24,
               seed: int = 0, frameskip: int = 1) -> ScriptedRun:
    """Play the script on ``env_id`` (no sticky actions) and keep every frame."""
    for name, value, low in (("noops", noops, 0), ("press", press, 1), ("release", release, 1),
                             ("frameskip", frameskip, 1)):
        if value < low:
            raise UsageError(f"--{name} must be >= {low}, got {value}")
    # One game, both pictures: the grayscale frame is the emulator's own
    # (``getScreenGrayscale``, what an ``obs_type="grayscale"`` environment returns)
    spec = EnvSpec(id=env_id, kwargs=EnvKwargs(obs_type="rgb", frameskip=frameskip,
                                                repeat_action_probability=0.0))
    try:
        env = make_env(spec)
    except EnvError as exc:  # an unknown id is bad input (exit 2), not a failure of a run
        raise UsageError(str(exc)) from None
    try:
        ale = env.unwrapped.ale
        meanings = tuple(env.unwrapped.get_action_meanings())
        steps, windows = script_actions(meanings, noops, press, release)
        obs, _ = env.reset(seed=seed)
        frames = {"rgb": [obs], "grayscale": [ale.getScreenGrayscale()]}
        rewards = 0.0
        for meaning in steps:
            obs, reward, terminated, truncated, _ = env.step(meanings.index(meaning))
            frames["rgb"].append(obs)
            frames["grayscale"].append(ale.getScreenGrayscale())
            rewards += float(reward)
            if terminated or truncated:
                break
    finally:
        env.close()
    count = min(len(frames["rgb"]), len(frames["grayscale"]))
    return ScriptedRun(env_id, frameskip, meanings, np.stack(frames["rgb"][:count]),
                       np.stack(frames["grayscale"][:count]), tuple(steps[:count - 1]), noops,
                       tuple(w for w in windows if w.end <= count), rewards)
