"""What an evaluation plays: the spec as the protocol sets it up, and its identity (hash).

An :class:`EvalPlan` is plain data (picklable, JSON-able): it is what the
parent process sends to every worker, local or on a Ray cluster, and what a
results directory's ``run.json`` records.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import yaml

from pct_core.binding.check import CheckedSpec, check_spec
from pct_core.binding.envs import ale_game, known_env_ids, suggest_env_ids
from pct_core.errors import UsageError
from pct_core.evaluation.protocols import (
    PROTOCOLS,
    protocol_env,
    protocol_env_of,
    protocol_noop_max,
)
from pct_core.games import game_of
from pct_core.plugins.registry import PluginRegistry, load_plugins
from pct_core.spec.load import LoadedSpec, load_spec, parse_spec
from pct_core.spec.model import ONE_AXIS_KEYS, EnvSpec, ReorganisationSpec, RunSpec
from pct_core.spec.section_hash import matches_legacy
from pct_core.spec.yaml_lines import LocatedData

_NOT_BEHAVIOUR = {"name", "description", "run", "tune", "reorganisation"}


@dataclass(frozen=True)
class EvalPlan:
    """Everything that decides an evaluation's scores, and nothing else."""

    spec_file: str
    spec_name: str
    spec_data: dict[str, Any]
    """The spec as played: its env replaced by the protocol's (JSON data)."""
    spec_hash: str
    protocol: str
    game: str
    seed: int
    """Episode i plays seed + i."""
    noop_max: int
    max_frames: int | None
    agent: str = "hierarchy"
    """What picks the actions: a name in :data:`pct_core.evaluation.agents.AGENT_KINDS`."""
    section_in_hash: bool = False
    """Whether ``spec_hash`` mixes in the ``reorganisation:`` section (the reorganising
    agent plays it)."""

    def is_earlier_hash(self, recorded: object) -> bool:
        """Whether ``recorded`` is this plan's spec hash as an earlier release wrote it: one
        that mixed in the section with every key at its value, where the keys added since
        hold their defaults (:mod:`pct_core.spec.section_hash`)."""
        if not self.section_in_hash or "reorganisation" not in self.spec_data:
            return False
        try:
            section = ReorganisationSpec.model_validate(self.spec_data["reorganisation"])
        except ValueError:  # not a section this release reads back: not the same evaluation
            return False
        return matches_legacy(section, recorded, prefix=spec_hash(self.spec_data))

    @property
    def env_id(self) -> str:
        return self.spec_data["env"]["id"]

    @property
    def env_kwargs(self) -> dict[str, Any]:
        return dict(self.spec_data["env"].get("kwargs", {}))

    def identity(self) -> dict[str, Any]:
        """The fields two runs must share to be the same evaluation (resumable into one DIR).

        The spec hash covers the environment as the protocol sets it up.
        """
        return {"protocol": self.protocol, "spec_hash": self.spec_hash, "seed": self.seed,
                "noop_max": self.noop_max, "max_frames": self.max_frames, "agent": self.agent}

    def as_dict(self) -> dict[str, Any]:
        return asdict(self)

    def spec_yaml(self, episodes: int) -> str:
        """The spec as played, with ``run`` set so ``pct run FILE --seed S+i`` replays episode i.

        A random agent's plan has no hierarchy: its copy is the environment and
        the ``run`` settings it played, and says how to replay an episode.
        """
        data = _loadable(self.spec_data)
        if self.agent != "hierarchy":
            data["run"] = {"episodes": episodes, "seed": self.seed, "noop_max": self.noop_max,
                           **({"max_frames": self.max_frames} if self.max_frames else {})}
            header = (f"# The environment the {self.agent} agent played under `pct eval --agent "
                      f"{self.agent} --protocol {self.protocol}` (from {self.spec_file}).\n"
                      f"# Not a hierarchy: `pct run` cannot play it. Replay episode i alone with:\n"
                      f"#   pct eval --agent {self.agent} {self.spec_file} --protocol "
                      f"{self.protocol} --episodes 1 --seed {self.seed}+i --out NEW_DIR\n")
            return header + yaml.safe_dump(data, sort_keys=False, default_flow_style=None,
                                           width=100)
        data["run"] = {"episodes": episodes, "seed": self.seed, "noop_max": self.noop_max,
                       **({"max_frames": self.max_frames} if self.max_frames else {})}
        header = (f"# {self.spec_name} as played by `pct eval --protocol {self.protocol}` "
                  f"(from {self.spec_file}).\n"
                  f"# Spec hash {self.spec_hash}. Replay episode i alone with:\n"
                  f"#   pct run THIS_FILE --seed {self.seed}+i\n")
        return header + yaml.safe_dump(data, sort_keys=False, default_flow_style=None, width=100)


def _strip_descriptions(value: Any) -> Any:
    if isinstance(value, dict):
        return {k: _strip_descriptions(v) for k, v in value.items() if k != "description"}
    if isinstance(value, list):
        return [_strip_descriptions(v) for v in value]
    return value


def _loadable(data: dict[str, Any]) -> dict[str, Any]:
    """The dumped spec as a file that loads again: an actuator with ``axes`` is dumped with the
    one-axis keys at their defaults too, which the loader refuses beside ``axes`` (the spec
    hash stays that of the full dump)."""
    data = dict(data)
    actuator = data.get("actuator")
    if isinstance(actuator, dict) and actuator.get("axes"):
        data["actuator"] = {k: v for k, v in actuator.items() if k not in ONE_AXIS_KEYS}
    return data


def spec_hash(spec_data: dict[str, Any]) -> str:
    """Hash of the parts of a spec that change how it plays (env, perception, units, actuator).

    Names, descriptions, ``run`` defaults, ``tune`` ranges, the ``reorganisation`` section
    (which only `pct reorganise` and `pct eval --agent reorganising` read) and a unit's
    ``kind`` are left out (and an empty ``lookahead``), so editing a comment or a description, or writing a unit as the
    switch it is, does not make a results directory foreign.
    """
    behaviour = {k: v for k, v in spec_data.items() if k not in _NOT_BEHAVIOUR}
    if not behaviour.get("lookahead"):  # added after 0.3: a spec without one hashes as before
        behaviour.pop("lookahead", None)
    units = behaviour.get("units")
    if isinstance(units, dict):  # a unit written as a switch plays as the unit it stands for
        behaviour["units"] = {name: {k: v for k, v in unit.items() if k != "kind"}
                              if isinstance(unit, dict) else unit for name, unit in units.items()}
    text = json.dumps(_strip_descriptions(behaviour), sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def protocol_spec(loaded: LoadedSpec, protocol_name: str) -> LoadedSpec:
    """``loaded`` with its env replaced by the protocol's (line numbers kept for messages)."""
    protocol = PROTOCOLS[protocol_name]
    spec = loaded.spec
    env = protocol_env(spec, protocol)
    return LoadedSpec(spec.model_copy(update={"env": env}), loaded.located)


def make_plan(spec_path: str, protocol_name: str, *, seed: int | None = None,
              max_frames: int | None = None, registry: PluginRegistry | None = None,
              loaded: LoadedSpec | None = None) -> tuple[EvalPlan, CheckedSpec]:
    """Load ``spec_path`` (or take it ``loaded`` already), set it up for the protocol and
    check it against the env it will play.

    The spec is checked with the protocol's environment, so its actions are
    checked against that env's action set and the perceiver is built for its
    frameskip and observation type. Raises SpecError / UsageError.
    """
    loaded = protocol_spec(loaded if loaded is not None else load_spec(spec_path), protocol_name)
    checked = check_spec(loaded, registry if registry is not None else load_plugins())
    spec = checked.spec
    protocol = PROTOCOLS[protocol_name]
    data = spec.model_dump(mode="json", exclude_none=True)
    if max_frames is None and protocol.kwargs is None:
        max_frames = spec.run.max_frames
    plan = EvalPlan(
        spec_file=str(spec_path), spec_name=spec.name, spec_data=data, spec_hash=spec_hash(data),
        protocol=protocol_name, game=_game_or_id(spec.env.id),
        seed=spec.run.seed if seed is None else seed,
        noop_max=protocol_noop_max(spec, protocol), max_frames=max_frames)
    return plan, checked


def _game_or_id(env_id: str) -> str:
    try:
        return game_of(env_id)
    except Exception:
        return env_id


def check_plan(plan: EvalPlan, registry: PluginRegistry | None = None) -> CheckedSpec:
    """Re-check a plan's spec in a worker (its own plugins and emulator)."""
    loaded = parse_spec(LocatedData(plan.spec_data, plan.spec_file))
    return check_spec(loaded, registry if registry is not None else load_plugins())


SPEC_SUFFIXES = (".yaml", ".yml")


def is_spec_path(source: str) -> bool:
    """Whether ``source`` names a spec file (it exists, or ends in .yaml/.yml), not a game."""
    try:
        return source.endswith(SPEC_SUFFIXES) or Path(source).is_file()
    except OSError:  # a name too long for the file system: no file, so a game name (or neither)
        return False


def game_env(source: str) -> EnvSpec:
    """The environment of a game name (``Skiing``: ``ALE/Skiing-v5``) or a registered env id."""
    ids = set(known_env_ids())
    env_id = source if source in ids else f"ALE/{source}-v5"
    if env_id not in ids:
        close = ", ".join(suggest_env_ids(env_id))
        raise UsageError(f"{source!r} is neither a spec file nor a game or env id the emulator "
                         f"knows (did you mean: {close}?)")
    if ale_game(env_id) is None:  # gymnasium's own (CartPole-v1): every episode would fail
        raise UsageError(f"{source!r} is not an ALE Atari game: only ALE Atari games are "
                         "supported (e.g. Skiing, ALE/Pong-v5)")
    return EnvSpec(id=env_id)


def make_random_plan(source: str, protocol_name: str, *, seed: int | None = None,
                     max_frames: int | None = None,
                     loaded: LoadedSpec | None = None) -> EvalPlan:
    """The random agent's plan for a spec file's game or a game / env id, under the protocol.

    Only the environment matters: under ``paper`` and ``machado`` it is the
    protocol's environment for the game (the spec's observation type is
    dropped, its mode and difficulty kept), so the random agent's plan, and its
    results directory, are the same whether it was given a spec or the game.
    Under ``spec`` it is exactly the spec's environment with its ``run.noop_max``.
    """
    if loaded is not None or is_spec_path(source):
        spec = (loaded if loaded is not None else load_spec(source)).spec
        env, run = spec.env, spec.run
    else:
        env, run = game_env(source), RunSpec()
    protocol = PROTOCOLS[protocol_name]
    played = protocol_env_of(env, protocol, keep=("mode", "difficulty"))
    if max_frames is None and protocol.kwargs is None:
        max_frames = run.max_frames
    env_data = played.model_dump(mode="json", exclude_none=True)
    return EvalPlan(
        spec_file=source, spec_name="random", spec_data={"name": "random", "env": env_data},
        spec_hash=spec_hash({"env": env_data, "agent": "random"}), protocol=protocol_name,
        game=_game_or_id(played.id), seed=run.seed if seed is None else seed,
        noop_max=run.noop_max if protocol.noop_max is None else protocol.noop_max,
        max_frames=max_frames, agent="random")
