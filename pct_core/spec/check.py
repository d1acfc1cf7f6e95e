"""Cross-reference checks of a spec against the installed plugins and the environment.

After :mod:`pct_core.spec.load` has checked structure and types, this module
checks what only the live system knows: that the perception plugin exists and
accepts the parameters, that every perceived or referenced signal is one the
plugin provides, that references name existing units without cycles, that the
environment id exists, and that the actuator's actions are in the game's
action meanings. All problems are collected and raised together.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from pydantic import BaseModel, ValidationError

from pct_core.api import EnvInfo, PerceptionProvider
from pct_core.control.actuator import missing_combinations, parts_of
from pct_core.errors import EnvError, Problem, SpecError, allowed
from pct_core.play.envs import describe_env, make_env
from pct_core.plugins.registry import PluginRegistry, load_plugins
from pct_core.spec.load import LoadedSpec, load_spec, pydantic_problems
from pct_core.spec.model import ActuatorSpec, HierarchySpec

CORE_SIGNALS = {"press_rate": "the actuator's signed press rate (-1..1), a leaky average of "
                "its own presses: the proprioceptive signal of the bottom level"}
PRESS_RATE_PREFIX = "press_rate_"
"""``press_rate_<axis>``: the press rate of one axis of an actuator with ``axes``."""


def axis_press_rate_signals(actuator: ActuatorSpec) -> dict[str, str]:
    """``press_rate_<axis>`` -> description, one per axis of ``actuator.axes`` (none otherwise)."""
    return {f"{PRESS_RATE_PREFIX}{name}": f"signed press rate (-1..1) of the actuator's "
            f"{name!r} axis" for name in actuator.axes or ()}


def core_signals(actuator: ActuatorSpec) -> dict[str, str]:
    """The signals the core adds for a spec with this actuator: ``press_rate`` and one per axis."""
    return {**CORE_SIGNALS, **axis_press_rate_signals(actuator)}


def is_reserved_signal(name: str) -> bool:
    """Names a perception provider may not declare: ``press_rate`` and ``press_rate_*``."""
    return name in CORE_SIGNALS or name.startswith(PRESS_RATE_PREFIX)


@dataclass(frozen=True)
class CheckedSpec:
    """A spec that passed every check, with what it resolved to."""

    spec: HierarchySpec
    file: str
    provider: PerceptionProvider
    params: Any
    env_info: EnvInfo
    order: tuple[str, ...]
    """Units in step order: every unit after the unit its reference comes from."""
    levels: dict[str, int]


def check_spec(loaded: LoadedSpec, registry: PluginRegistry) -> CheckedSpec:
    """Run every cross-reference check; raise :class:`SpecError` listing all problems."""
    spec, located = loaded.spec, loaded.located
    problems: list[Problem] = []

    provider, params = _check_plugin(loaded, registry, problems)
    signals = core_signals(spec.actuator)
    if provider is not None:
        _check_reserved_signals(loaded, registry, provider, problems)
        signals = {**signals, **provider.signals}
        _check_signals(loaded, signals, provider, problems)
    order, levels = _check_wiring(loaded, problems)
    env_info = _check_env(loaded, provider, problems)
    if provider is not None and env_info is not None:
        _check_requirements(loaded, registry, provider, env_info, problems)
    if problems or provider is None or env_info is None:
        raise SpecError(problems)
    return CheckedSpec(spec, located.file, provider, params, env_info, order, levels)


def _check_plugin(loaded: LoadedSpec, registry: PluginRegistry,
                  problems: list[Problem]) -> tuple[PerceptionProvider | None, Any]:
    spec, located = loaded.spec, loaded.located
    providers = registry.providers
    provider = providers.get(spec.perception.plugin)
    if provider is None:
        hint = ""
        failed = [f.name for f in registry.failures]
        if failed:
            hint = f"; plugins that failed to load: {', '.join(failed)} (see `pct plugins`)"
        problems.append(located.problem(("perception", "plugin"),
                        f"unknown perception plugin {spec.perception.plugin!r}"
                        + allowed(sorted(providers)) + hint))
        return None, None
    return provider, _check_params(provider, spec.perception.params, loaded, problems)


def _check_params(provider: PerceptionProvider, params: dict[str, Any], loaded: LoadedSpec,
                  problems: list[Problem]) -> Any:
    model: type[BaseModel] | None = provider.params_model
    if model is None:
        for key in params:
            problems.append(loaded.located.problem(("perception", "params", key),
                            f"perception '{provider.name}' takes no parameters"))
        return None
    try:
        return model.model_validate(params)
    except ValidationError as exc:
        problems.extend(pydantic_problems(exc, loaded.located, model, ("perception", "params")))
        return None


def _check_signals(loaded: LoadedSpec, signals: dict[str, str], provider: PerceptionProvider,
                   problems: list[Problem]) -> None:
    spec, located = loaded.spec, loaded.located

    def need(name: str | None, path: tuple) -> None:
        if name is not None and name not in signals:
            problems.append(located.problem(path, f"unknown signal {name!r} of perception "
                                            f"'{provider.name}'" + allowed(signals)))

    for unit_name, unit in spec.units.items():
        for signal in unit.perception.signals:
            need(signal, ("units", unit_name, "perception", "signals", signal))
        need(unit.reference.signal, ("units", unit_name, "reference", "signal"))
    launch = spec.actuator.launch
    if launch.enabled:
        when = launch.when or provider.launch_signal
        need(when, ("actuator", "launch", "when"))
        if when is None:
            problems.append(located.problem(("actuator", "launch"), f"perception "
                            f"'{provider.name}' has no launch signal: set launch.when, or "
                            "launch.enabled: false"))


def _check_wiring(loaded: LoadedSpec, problems: list[Problem]) -> tuple[tuple[str, ...], dict[str, int]]:
    """Check references between units; return the step order and each unit's level."""
    spec, located = loaded.spec, loaded.located
    names = list(spec.units)
    parent: dict[str, str | None] = {}
    for name, unit in spec.units.items():
        source = unit.reference.unit
        if source is not None and source not in spec.units:
            problems.append(located.problem(("units", name, "reference", "unit"),
                            f"unknown unit {source!r}" + allowed(n for n in names if n != name)))
            source = None
        elif source == name:
            problems.append(located.problem(("units", name, "reference", "unit"),
                            "a unit cannot be its own reference"))
            source = None
        parent[name] = source

    levels: dict[str, int] = {}
    order: list[str] = []
    reported: set[str] = set()
    for name in names:
        chain: list[str] = []
        current: str | None = name
        while current is not None and current not in levels:
            if current in chain:
                cycle = chain[chain.index(current):] + [current]
                if not reported & set(cycle):
                    problems.append(located.problem(("units", current, "reference", "unit"),
                                    "references form a cycle: " + " -> ".join(cycle)))
                    reported.update(cycle)
                break
            chain.append(current)
            current = parent[current]
        else:
            base = levels[current] if current is not None else 0
            for depth, unit in enumerate(reversed(chain), start=1):
                levels[unit] = base + depth
                order.append(unit)
    actuator_inputs = [(("actuator", "input"), spec.actuator.input)]
    actuator_inputs += [(("actuator", "axes", axis, "input"), spec.actuator.axes[axis].input)
                        for axis in spec.actuator.axes or ()]
    for path, actuator_input in actuator_inputs:
        if actuator_input is not None and actuator_input not in spec.units:
            problems.append(located.problem(path, f"unknown unit {actuator_input!r}"
                                            + allowed(names)))
    return tuple(order), levels


def _check_env(loaded: LoadedSpec, provider: PerceptionProvider | None,
               problems: list[Problem]) -> EnvInfo | None:
    spec, located = loaded.spec, loaded.located
    try:
        env = make_env(spec.env)
    except EnvError as exc:
        key = ("env", "id") if "unknown environment id" in str(exc) else ("env", "kwargs")
        problems.append(located.problem(key, str(exc)))
        return None
    try:
        info = describe_env(env, spec.env.id)
    finally:
        env.close()
    meanings = info.action_meanings
    actuator = spec.actuator
    launch_action = actuator.launch.action or (provider.launch_action if provider else None)
    checks: list[tuple[tuple, str | None]] = []
    if actuator.axes is None:
        checks += [(("actuator", "positive"), actuator.positive),
                   (("actuator", "negative"), actuator.negative),
                   (("actuator", "neutral"), actuator.neutral)]
    if actuator.launch.enabled and launch_action is not None:
        checks.append((("actuator", "launch", "action"), launch_action))
    for path, action in checks:
        if action not in meanings:
            problems.append(located.problem(path, f"action {action!r} is not one of "
                            f"{spec.env.id}'s actions" + allowed(meanings)))
    if actuator.axes is not None:
        _check_axes(loaded, actuator, meanings, problems)
    return info


def _check_axes(loaded: LoadedSpec, actuator: ActuatorSpec, meanings: tuple[str, ...],
                problems: list[Problem]) -> None:
    """Every axis presses buttons, and every combination of axes is one of the game's actions."""
    located, env_id = loaded.located, loaded.spec.env.id
    axes = actuator.axes or {}
    bad = False
    for name, axis in axes.items():
        for key in ("positive", "negative"):
            meaning = getattr(axis, key)
            if meaning is not None and not parts_of(meaning):
                bad = True
                problems.append(located.problem(("actuator", "axes", name, key),
                                f"{meaning!r} is not a button of an axis (UP, DOWN, RIGHT, "
                                "LEFT, FIRE or a combination such as UPRIGHT); "
                                f"{env_id}'s actions" + allowed(meanings)))
    if bad:
        return
    missing = missing_combinations(axes, meanings)
    if missing:
        problems.append(located.problem(("actuator", "axes"), f"the axes combine into "
                        f"{', '.join(missing)}, not {'one' if len(missing) == 1 else 'ones'} of "
                        f"{env_id}'s actions (try env.kwargs.full_action_space: true, or fewer "
                        "axes)" + allowed(meanings)))


def _plugin_label(registry: PluginRegistry, provider: PerceptionProvider) -> str:
    owner = registry.provider_owner(provider.name)
    return (f"perception '{provider.name}' of plugin '{owner.name}' ({owner.distribution})"
            if owner is not None else f"perception '{provider.name}'")


def _check_reserved_signals(loaded: LoadedSpec, registry: PluginRegistry,
                            provider: PerceptionProvider, problems: list[Problem]) -> None:
    reserved = [name for name in provider.signals if is_reserved_signal(name)]
    if reserved:
        problems.append(loaded.located.problem(("perception", "plugin"),
                        f"{_plugin_label(registry, provider)} declares the reserved core "
                        f"signal{'s' if len(reserved) > 1 else ''} "
                        f"{', '.join(map(repr, reserved))}: press_rate and press_rate_<axis> are "
                        "the actuator's; the plugin must rename them"))


def _check_requirements(loaded: LoadedSpec, registry: PluginRegistry,
                        provider: PerceptionProvider, env_info: EnvInfo,
                        problems: list[Problem]) -> None:
    """What the provider declares it needs (``requires_obs_type``) against the environment."""
    needed = provider.requires_obs_type
    if needed is None or needed == env_info.obs_type:
        return
    spec, located = loaded.spec, loaded.located
    given = spec.env.kwargs.obs_type is not None
    path = ("env", "kwargs", "obs_type") if given else ("env", "id")
    source = "" if given else f" ({spec.env.id}'s default)"
    problems.append(located.problem(path, f"{_plugin_label(registry, provider)} needs "
                    f"obs_type {needed!r} frames, not {env_info.obs_type!r}{source}; set "
                    f"env.kwargs.obs_type: {needed}"))


def load_checked_spec(path: str | Path, registry: PluginRegistry | None = None) -> CheckedSpec:
    """Load, validate and cross-check a spec file; raises :class:`~pct_core.errors.SpecError`."""
    return check_spec(load_spec(path), registry if registry is not None else load_plugins())
