"""Creating ALE environments through gymnasium, with one-line errors."""

from __future__ import annotations

import difflib
from functools import lru_cache
from typing import Any

import gymnasium as gym

from pct_core.api import EnvInfo
from pct_core.binding.env_pool import current_pool
from pct_core.binding.seeded_reset import QuickSeededReset
from pct_core.errors import EnvError, EnvIdError
from pct_core.spec.model import EnvSpec


def register_ale() -> None:
    """Make the ``ALE/*`` and ``*NoFrameskip-v4`` ids known to gymnasium (idempotent).

    Also keeps the emulator's start-up banner off stderr: our commands' stderr is
    for one-line errors (ALE warnings and errors still show).
    """
    import ale_py

    ale_py.ALEInterface.setLoggerMode(ale_py.LoggerMode.Warning)
    gym.register_envs(ale_py)


def known_env_ids() -> list[str]:
    register_ale()
    return sorted(gym.registry)


def suggest_env_ids(env_id: str, limit: int = 3) -> list[str]:
    """Registered ids close to ``env_id``, for an error message."""
    ids = known_env_ids()
    close = difflib.get_close_matches(env_id, ids, n=limit, cutoff=0.5)
    return close or [i for i in ids if i.startswith("ALE/")][:limit]


def _is_ale(env_id: str) -> bool:
    entry = gym.registry[env_id].entry_point
    if isinstance(entry, str):
        return entry.split(":")[0].split(".")[0] == "ale_py"
    return getattr(entry, "__module__", "").split(".")[0] == "ale_py"


def ale_game(env_id: str) -> str | None:
    """The ALE game an id plays (``"breakout"`` for ``BreakoutNoFrameskip-v4``), if known."""
    register_ale()
    spec = gym.registry.get(env_id)
    if spec is None or not _is_ale(env_id):
        return None
    game = spec.kwargs.get("game")
    return str(game) if game is not None else None


def env_kwargs(spec: EnvSpec) -> dict[str, Any]:
    """The keyword arguments the spec sets (unset ones keep the id's defaults)."""
    return spec.kwargs.model_dump(exclude_none=True)


def make_env(spec: EnvSpec, render_mode: str | None = None) -> gym.Env:
    """Create the environment described by ``spec``; raise :class:`EnvError` on failure.

    Inside :func:`~pct_core.binding.env_pool.pooled_envs` (every ``pct`` command) an
    environment of the same id, kwargs and render mode closed earlier is handed out again
    instead of loading the ROM once more.
    """
    kwargs = env_kwargs(spec)
    if render_mode is not None:
        kwargs["render_mode"] = render_mode
    return _create(spec.id, kwargs)


def _pool_key(env_id: str, kwargs: dict[str, Any]) -> tuple[Any, ...] | None:
    """The key environments are pooled by (None: this one is not pooled)."""
    if kwargs.get("render_mode") not in (None, "rgb_array"):
        return None  # a window on the screen belongs to its one run
    key = (env_id, tuple(sorted(kwargs.items())))
    try:
        hash(key)
    except TypeError:
        return None
    return key


def _create(env_id: str, kwargs: dict[str, Any]) -> gym.Env:
    pool = current_pool()
    key = _pool_key(env_id, kwargs) if pool is not None else None
    idle = pool.take(key) if key is not None else None
    if idle is not None:
        return QuickSeededReset(idle.env, pool=pool, key=key, idle=idle)
    register_ale()
    if env_id not in gym.registry:
        raise EnvIdError(f"unknown environment id {env_id!r} (did you mean: "
                         f"{', '.join(suggest_env_ids(env_id))}?)")
    if not _is_ale(env_id):
        raise EnvIdError(f"{env_id!r} is not an ALE Atari environment: only ALE Atari games "
                         "are supported (e.g. BreakoutNoFrameskip-v4, ALE/Pong-v5)")
    try:
        env = gym.make(env_id, disable_env_checker=True, **kwargs)
    except Exception as exc:  # gymnasium/ALE raise many types; all become one line
        raise EnvError(f"cannot create {env_id!r}: {' '.join(str(exc).split())}") from None
    if not QuickSeededReset.applies_to(env):
        return env
    return QuickSeededReset(env, pool=pool if key is not None else None, key=key)


def env_info(spec: EnvSpec) -> EnvInfo:
    """The facts of the environment ``spec`` describes; raise :class:`EnvError` as
    :func:`make_env` does.

    Creating an ALE environment loads its ROM (about 0.1 s), and the facts depend only on the
    id and the keyword arguments, so each distinct pair is created once per process (a failure
    is not remembered: it is raised again on the next call).
    """
    items = tuple(sorted(env_kwargs(spec).items()))
    try:
        hash(items)
    except TypeError:  # a value that cannot be a key (none of the ALE's kwargs): no memo
        return _described(spec.id, dict(items))
    return _env_info(spec.id, items)


@lru_cache(maxsize=64)
def _env_info(env_id: str, items: tuple[tuple[str, Any], ...]) -> EnvInfo:
    return _described(env_id, dict(items))


def _described(env_id: str, kwargs: dict[str, Any]) -> EnvInfo:
    env = _create(env_id, kwargs)
    try:
        return describe_env(env, env_id)
    finally:
        env.close()


def describe_env(env: gym.Env, env_id: str) -> EnvInfo:
    """The facts a perceiver is built for."""
    ale_env = env.unwrapped
    obs_type = getattr(ale_env, "_obs_type", "rgb")
    frameskip = getattr(ale_env, "_frameskip", 1)
    if not isinstance(frameskip, int):  # a (low, high) range of random frameskips
        frameskip = int(round(sum(frameskip) / 2))
    return EnvInfo(
        env_id=env_id,
        obs_shape=tuple(env.observation_space.shape or ()),
        obs_type=str(obs_type),
        frameskip=int(frameskip),
        action_meanings=tuple(ale_env.get_action_meanings()),
        repeat_action_probability=_sticky(ale_env),
    )


def _sticky(ale_env: object) -> float:
    """The emulator's repeat_action_probability (0 if it cannot say)."""
    try:
        return float(ale_env.ale.getFloat("repeat_action_probability"))  # type: ignore[attr-defined]
    except Exception:  # not an ALE env, or an ale-py without it: no sticky actions known
        return 0.0
