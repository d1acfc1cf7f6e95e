"""Protocol fit: is a hierarchy written for the frameskip a protocol plays?

A hierarchy's numbers (gains, dead bands, perception time constants) are
tuned for the environment its spec names: ``BreakoutNoFrameskip-v4`` steps one
frame per action, ``ALE/Breakout-v5`` four. Played at another frameskip the
same numbers make another, usually much worse, controller (``breakout.yaml``
under the machado protocol scores about 78; ``breakout-v5.yaml``, written for
frameskip 4, about 480). So ``pct eval`` refuses a protocol whose frameskip is
not the one the spec's own environment has, names the shipped specs beside it
that fit, and plays anyway with ``--force``.

The frameskips a spec is written for are its ``env.frameskips`` if set (one spec
for several protocols, its times and speeds written per frame), else its
``env.kwargs.frameskip``, else the default of its ``env.id`` (1 for
``*NoFrameskip-v4``, 4 for ``ALE/*-v5``).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import gymnasium as gym

from pct_core.binding.envs import register_ale
from pct_core.errors import UsageError
from pct_core.evaluation.protocols import Protocol
from pct_core.games import game_name
from pct_core.spec.load import read_spec_file
from pct_core.spec.model import EnvSpec


def written_for_frameskip(env_id: str, kwargs: dict[str, Any]) -> int | None:
    """The fixed frameskip an environment plays (None: unknown id, or a random frameskip)."""
    if kwargs.get("frameskip") is not None:
        value = kwargs["frameskip"]
    else:
        register_ale()
        if env_id not in gym.registry:
            return None
        value = gym.spec(env_id).kwargs.get("frameskip")
    return value if isinstance(value, int) else None


def written_for(env: EnvSpec) -> tuple[int, ...] | None:
    """The frameskips ``env``'s hierarchy is written for (None: not known, not checked)."""
    if env.frameskips is not None:
        return tuple(env.frameskips)
    own = written_for_frameskip(env.id, env.kwargs.model_dump(exclude_none=True))
    return None if own is None else (own,)


def _env_of(path: Path) -> EnvSpec | None:
    """The ``env`` section of a YAML spec file, or None if it is not a valid one.

    Read the way every spec is read (a regular file, its size capped); a pipe or
    a device beside the spec is not a candidate and is not opened.
    """
    if not path.is_file():
        return None
    try:
        return EnvSpec.model_validate(read_spec_file(path).data["env"])
    except Exception:  # not a spec: not a candidate
        return None


def fitting_specs(spec_path: Path, game: str, frameskip: int) -> list[Path]:
    """The specs beside ``spec_path`` (same directory) for ``game`` written for ``frameskip``."""
    found = []
    for path in sorted(spec_path.parent.glob("*.yaml")):
        env = _env_of(path)
        if (path.resolve() != spec_path.resolve() and env is not None
                and game_name(env.id) == game and frameskip in (written_for(env) or ())):
            found.append(path)
    return found


def check_fit(spec_path: str, env: EnvSpec, protocol: Protocol) -> None:
    """Raise a one-line :class:`UsageError` if ``protocol`` plays another frameskip than ``env``'s."""
    if protocol.kwargs is None or protocol.kwargs.get("frameskip") is None:
        return
    wanted = protocol.kwargs["frameskip"]
    fits = written_for(env)
    if fits is None or wanted in fits:
        return
    own = "/".join(str(f) for f in fits)
    game = game_name(env.id)
    others = fitting_specs(Path(spec_path), game, wanted) if game else []
    advice = (f"use {' or '.join(str(p) for p in others)}, or --force to play it anyway"
              if others else "no spec beside it is; --force plays it anyway")
    raise UsageError(f"{spec_path} is written for frameskip {own} ({env.id}); the "
                     f"{protocol.name} protocol plays frameskip {wanted}: {advice}")
