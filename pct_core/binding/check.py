"""Cross-reference checks of a spec against the installed plugins and the environment.

After :mod:`pct_core.spec.load` has checked structure and types, this module
checks what only the live system knows: that the perception plugin exists and
accepts the parameters, that every perceived or referenced signal is one the
plugin provides, that references name existing units without cycles, that the
environment id exists, and that the actuator's actions are in the game's
action meanings. All problems are collected and raised together.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from pydantic import BaseModel, ValidationError

from pct_core.api import EnvInfo, ForwardModelEntry, PerceptionProvider
from pct_core.binding.envs import ale_game, env_info
from pct_core.control.actuator import missing_combinations, parts_of
from pct_core.control.functions import FunctionParams, FunctionRegistry, OutputFunctionEntry
from pct_core.control.lookahead import ACTIVE, signal_name
from pct_core.control.reorganise import LIMITED_FUNCTIONS, OVER_LIMIT_FUNCTIONS
from pct_core.control.signals import (  # noqa: F401  (re-exported: the 0.2 names)
    CORE_SIGNALS,
    PRESS_RATE_PREFIX,
    axis_press_rate_signals,
    core_signals,
    is_reserved_signal,
)
from pct_core.errors import EnvError, EnvIdError, Problem, SpecError, allowed
from pct_core.plugins.registry import PluginRegistry, load_plugins
from pct_core.spec.load import LoadedSpec, load_spec, pydantic_problems
from pct_core.spec.model import (
    ActuatorSpec,
    HierarchySpec,
    LaunchSpec,
    LookaheadSpec,
    ReferenceInput,
)
from pct_core.spec.switches import SWITCH as SWITCH_KIND


@dataclass(frozen=True)
class CheckedLookahead:
    """One look-ahead of a spec, resolved: its section, forward model and validated params."""

    name: str
    spec: LookaheadSpec
    entry: ForwardModelEntry
    params: Any

    @property
    def signals(self) -> dict[str, str]:
        """The signals it adds (``<name>.active``, then one per candidate) -> description."""
        out = {signal_name(self.name, ACTIVE): f"1 while look-ahead {self.name!r} "
               f"({self.entry.name}) has something to score, else 0 (its scores are then 0)"}
        for candidate, press in self.spec.candidates.items():
            out[signal_name(self.name, candidate)] = (
                f"look-ahead {self.name!r}: the best score of {self.entry.name} over the "
                f"{self.spec.horizon}-step plans that press {press} now ({self.entry.summary})")
        return out

@dataclass(frozen=True)
class CheckedSpec:
    """A spec that passed every check, with what it resolved to."""

    spec: HierarchySpec
    file: str
    provider: PerceptionProvider
    params: Any
    env_info: EnvInfo
    order: tuple[str, ...]
    """Units in control order (top-down): every unit after the units its reference reads."""
    levels: dict[str, int]
    outputs: dict[str, tuple[OutputFunctionEntry, FunctionParams]]
    """Each unit's output function entry and its validated parameters."""
    perception_order: tuple[str, ...] = ()
    """Units in perception order (bottom-up): every unit after the units it perceives."""
    signals: Mapping[str, str] = field(default_factory=dict)
    """The provider's signals for these parameters (:meth:`PerceptionProvider.signals_of`)."""
    lookahead: tuple[CheckedLookahead, ...] = ()
    """The spec's look-aheads, in file order (their signals follow the provider's)."""

    @property
    def lookahead_signals(self) -> dict[str, str]:
        """Every look-ahead's signals -> description, in order."""
        return {name: text for item in self.lookahead for name, text in item.signals.items()}


def check_spec(loaded: LoadedSpec, registry: PluginRegistry) -> CheckedSpec:
    """Run every cross-reference check; raise :class:`SpecError` listing all problems."""
    spec, located = loaded.spec, loaded.located
    problems: list[Problem] = []

    provider, params = _check_plugin(loaded, registry, problems)
    outputs = _check_outputs(loaded, registry.functions, problems)
    signals = core_signals(spec.actuator)
    provided: Mapping[str, str] = {}
    ready = provider is not None and (params is not None or provider.params_model is None)
    if ready:
        provided = provider.signals_of(params)
        _check_reserved_signals(loaded, registry, provider, provided, problems)
        signals = {**signals, **provided}
    lookahead = _check_lookahead(loaded, registry, provider, signals, problems)
    if ready:
        # a look-ahead with a problem of its own still names its signals (no second error)
        signals = {**signals, **{signal_name(name, c): "" for name, section
                                 in spec.lookahead.items()
                                 for c in (ACTIVE, *section.candidates)}}
        _check_signals(loaded, signals, provider, outputs, problems)  # type: ignore[arg-type]
    order, levels = _check_wiring(loaded, outputs, problems)
    perception_order = _check_perceptual_wiring(loaded, problems)
    _check_reorganisation(loaded, outputs, levels, problems)
    env_info = _check_env(loaded, provider, problems)
    if provider is not None and env_info is not None:
        _check_requirements(loaded, registry, provider, env_info, problems)
        _check_game(loaded, provider, problems)
    if problems or provider is None or env_info is None:
        raise SpecError(problems)
    return CheckedSpec(spec, located.file, provider, params, env_info, order, levels, outputs,
                       perception_order, dict(provided), lookahead)


def _check_lookahead(loaded: LoadedSpec, registry: PluginRegistry,
                     provider: PerceptionProvider | None, signals: Mapping[str, str],
                     problems: list[Problem]) -> tuple[CheckedLookahead, ...]:
    """Each look-ahead: a registered forward model, parameters its model accepts, a state the
    perception reports, and signal names no other signal has."""
    located = loaded.located
    models = registry.forward_models
    out: list[CheckedLookahead] = []
    taken = set(signals)
    for name, section in loaded.spec.lookahead.items():
        path = ("lookahead", name)
        entry = models.get(section.model)
        if entry is None:
            problems.append(located.problem((*path, "model"), f"unknown forward model "
                            f"{section.model!r}" + allowed(sorted(models))))
            continue
        if provider is not None and entry.state not in provider.states:
            reads = sorted(m for m, e in models.items() if e.state in provider.states)
            problems.append(located.problem((*path, "model"), f"forward model {entry.name!r} "
                            f"reads state {entry.state!r}, which perception '{provider.name}' "
                            "does not report" + (allowed(reads) if reads else
                                                 " (it reports no state for forward models)")))
            continue
        params = _check_model_params(entry, section.params, loaded, path, problems)
        if params is None and entry.params_model is not None:
            continue
        item = CheckedLookahead(name, section, entry, params)
        clash = [signal for signal in item.signals if signal in taken]
        if clash:
            problems.append(located.problem(path, f"look-ahead {name!r} gives signal "
                            f"{clash[0]!r}, which another signal already has"))
            continue
        taken.update(item.signals)
        out.append(item)
    return tuple(out)


def _check_model_params(entry: ForwardModelEntry, params: dict[str, Any], loaded: LoadedSpec,
                        path: tuple, problems: list[Problem]) -> Any:
    model: type[BaseModel] | None = entry.params_model
    if model is None:
        for key in params:
            problems.append(loaded.located.problem((*path, "params", key),
                            f"forward model '{entry.name}' takes no parameters"))
        return None
    try:
        return model.model_validate(params)
    except ValidationError as exc:
        problems.extend(pydantic_problems(exc, loaded.located, model, (*path, "params")))
        return None


def _check_outputs(loaded: LoadedSpec, functions: FunctionRegistry, problems: list[Problem]
                   ) -> dict[str, tuple[OutputFunctionEntry, FunctionParams]]:
    """Each unit's output function: a registered name, and parameters its model accepts."""
    located = loaded.located
    outputs: dict[str, tuple[OutputFunctionEntry, FunctionParams]] = {}
    for name, unit in loaded.spec.units.items():
        path = ("units", name, "output")
        entry = functions.entries.get(unit.output.function)
        if entry is None:
            problems.append(located.problem((*path, "function"), f"invalid value "
                            f"{unit.output.function!r}" + allowed(functions.names)))
            continue
        try:
            outputs[name] = (entry, entry.params.model_validate(unit.output.params))
        except ValidationError as exc:
            problems.extend(pydantic_problems(exc, located, entry.params, path))
    return outputs


def _reference_reads(path: tuple, reference: ReferenceInput, kind: str
                     ) -> list[tuple[tuple, str]]:
    """``(key path, name)`` of every unit (``kind='unit'``) or signal a reference reads."""
    single = reference.unit if kind == "unit" else reference.signal
    if single is not None:
        return [((*path, kind), single)]
    return [((*path, f"{kind}s", name), name) for name in getattr(reference, f"{kind}s")]


def _reads(loaded: LoadedSpec, outputs: dict[str, tuple[OutputFunctionEntry, FunctionParams]],
           name: str, kind: str) -> list[tuple[tuple, str]]:
    """Units or signals that unit ``name``'s reference and output function read."""
    unit = loaded.spec.units[name]
    reads = _reference_reads(("units", name, "reference"), unit.reference, kind)
    if name in outputs:
        params = outputs[name][1]
        out = ("units", name, "output")
        for sub, reference in params.references():
            reads += _reference_reads((*out, *sub), reference, kind)
        if kind == "signal":
            reads += [((*out, *sub), signal) for sub, signal in params.signals()]
    return reads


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
                   outputs: dict[str, tuple[OutputFunctionEntry, FunctionParams]],
                   problems: list[Problem]) -> None:
    spec, located = loaded.spec, loaded.located

    def need(name: str | None, path: tuple) -> None:
        if name is None or name in signals:
            return
        if name in provider.retired_signals:
            problems.append(located.problem(path, f"signal {name!r} of perception "
                                            f"'{provider.name}' was retired: "
                                            f"{provider.retired_signals[name]}"))
        elif name in provider.signals:  # documented, but not given with these parameters
            problems.append(located.problem(path, f"signal {name!r} of perception "
                                            f"'{provider.name}' is not given with these "
                                            f"perception.params: {provider.signals[name]}"))
        else:
            problems.append(located.problem(path, f"unknown signal {name!r} of perception "
                                            f"'{provider.name}'" + allowed(signals)))

    for unit_name, unit in spec.units.items():
        for signal in unit.perception.signals:
            need(signal, ("units", unit_name, "perception", "signals", signal))
        for path, signal in _reads(loaded, outputs, unit_name, "signal"):
            need(signal, path)
    gate = spec.reorganisation.gate if spec.reorganisation is not None else None
    if gate is not None:
        for path, signal in _reference_reads(("reorganisation", "gate"), gate.source(), "signal"):
            need(signal, path)
    actuator = spec.actuator
    for name in actuator.dead_band_signals:
        need(name, ("actuator", "dead_band_signals", name))
    for axis_name, axis in (actuator.axes or {}).items():
        for name in axis.dead_band_signals:
            need(name, ("actuator", "axes", axis_name, "dead_band_signals", name))
    for path, band_units in [(("actuator",), actuator.dead_band_units)] + [
            (("actuator", "axes", name), axis.dead_band_units)
            for name, axis in (actuator.axes or {}).items()]:
        for name in band_units:
            if name not in spec.units:
                problems.append(located.problem(path + ("dead_band_units", name),
                                                f"unknown unit {name!r}" + allowed(spec.units)))
    launch = actuator.launch
    if launch_requested(launch, provider):
        when = launch.when or provider.launch_signal
        need(when, ("actuator", "launch", "when"))
        if when is None:
            problems.append(located.problem(("actuator", "launch"), f"perception "
                            f"'{provider.name}' has no launch signal: set launch.when, or "
                            "launch.enabled: false"))
        elif launch.action is None and provider.launch_action is None:
            problems.append(located.problem(("actuator", "launch"), f"perception "
                            f"'{provider.name}' has no launch action: set launch.action "
                            "(e.g. FIRE), or launch.enabled: false"))


def launch_requested(launch: LaunchSpec, provider: PerceptionProvider) -> bool:
    """Whether the spec launches: enabled, and asked for by the YAML or offered by the plugin.

    A provider without launch helpers (``launch_action``/``launch_signal``)
    plays without launching unless the YAML sets ``launch.when``/``action``
    or writes ``enabled: true`` itself.
    """
    if not launch.enabled:
        return False
    asked = bool(launch.model_fields_set & {"enabled", "when", "action"})
    offered = provider.launch_action is not None or provider.launch_signal is not None
    return asked or offered


def _check_wiring(loaded: LoadedSpec,
                  outputs: dict[str, tuple[OutputFunctionEntry, FunctionParams]],
                  problems: list[Problem]) -> tuple[tuple[str, ...], dict[str, int]]:
    """Check the units each reference reads; return the control order and each unit's level.

    A unit's level is 1 + the highest level among the units it reads (its
    reference's and its output function's sources); a unit that reads none is
    level 1. The order is depth-first in file order, every unit after its sources.
    """
    spec, located = loaded.spec, loaded.located
    sources = {name: _unit_sources(loaded, name, _reads(loaded, outputs, name, "unit"), problems)
               for name in spec.units}
    order = _depth_first(sources, "references", located, problems)
    levels: dict[str, int] = {}
    for name in order:
        levels[name] = 1 + max((levels[s] for s in sources[name] if s in levels), default=0)
    actuator_inputs = [(("actuator", "input"), spec.actuator.input)]
    actuator_inputs += [(("actuator", "axes", axis, "input"), spec.actuator.axes[axis].input)
                        for axis in spec.actuator.axes or ()]
    for path, actuator_input in actuator_inputs:
        if actuator_input is not None and actuator_input not in spec.units:
            problems.append(located.problem(path, f"unknown unit {actuator_input!r}"
                                            + allowed(spec.units)))
    return tuple(order), levels


def _check_reorganisation(loaded: LoadedSpec,
                          outputs: dict[str, tuple[OutputFunctionEntry, FunctionParams]],
                          levels: dict[str, int], problems: list[Problem]) -> None:
    """The ``reorganisation:`` section names units (or levels) that have the parameters it
    changes, and their values start inside its bounds."""
    spec, located = loaded.spec, loaded.located
    section = spec.reorganisation
    if section is None:
        return
    root = ("reorganisation",)
    named: list[tuple[tuple, str]] = []
    """(key path, unit) of every reorganising unit."""
    strict = section.units is not None
    """Units named one by one must have every parameter; a level's units those they have."""
    if section.levels is not None:
        known = sorted(set(levels.values()))
        for i, level in enumerate(section.levels):
            if level not in known:
                problems.append(located.problem((*root, "levels", i), f"no unit is at level "
                                                f"{level}" + allowed(known)))
            named += [((*root, "levels", i), n) for n in spec.units
                      if levels.get(n) == level and spec.units[n].kind != SWITCH_KIND]
    for i, name in enumerate(section.units or ()):
        if name not in spec.units:
            problems.append(located.problem((*root, "units", i), f"unknown unit {name!r}"
                                            + allowed(spec.units)))
        elif spec.units[name].kind == SWITCH_KIND:
            problems.append(located.problem((*root, "units", i), f"unit {name!r} is a switch: "
                                            "it has no gain, limit or weights to reorganise"))
        else:
            named.append(((*root, "units", i), name))
    written = located.data.get("reorganisation", {}) if isinstance(located.data, dict) else {}
    listed = written.get("error_of") if isinstance(written, dict) else None
    for name in section.error_of or ():
        if name not in spec.units:  # a list's item by its index, a mapping's by its key
            key = listed.index(name) if isinstance(listed, list) else name
            problems.append(located.problem((*root, "error_of", key), f"unknown unit {name!r}"
                                            + allowed(spec.units)))
    for name, term in (section.over_limit or {}).items():
        path = (*root, "over_limit", name)
        if name not in spec.units:
            problems.append(located.problem(path, f"unknown unit {name!r}"
                                            + allowed(spec.units)))
        elif spec.units[name].kind == SWITCH_KIND:
            problems.append(located.problem(path, f"unit {name!r} is a switch: it has no "
                                            "output limit"))
        elif name in outputs and term.limit is None:
            entry, params = outputs[name]
            limit = getattr(params, "limit", None)
            if entry.name not in OVER_LIMIT_FUNCTIONS or limit is None:
                problems.append(located.problem(
                    path, f"unit {name!r} has no output limit its drive could pass (a limit "
                    f"of one of: {', '.join(OVER_LIMIT_FUNCTIONS)}, or give the term a "
                    "`limit`)"))
    if section.gate is not None:
        for path, name in _reference_reads((*root, "gate"), section.gate.source(), "unit"):
            if name not in spec.units:
                problems.append(located.problem(path, f"unknown unit {name!r}"
                                                + allowed(spec.units)))
    parameters = section.parameters
    for path, name in named:
        unit = spec.units[name]
        bounds = parameters.gain
        if bounds is not None:
            if unit.gain == 0.0:
                if strict:
                    problems.append(located.problem(
                        path, f"unit {name!r} has gain 0, which cannot reorganise (its sign "
                        "is kept and it moves by factors): give it a gain, or leave it out"))
            elif not bounds.low <= abs(unit.gain) <= bounds.high:
                problems.append(located.problem(
                    (*root, "parameters", "gain"), f"unit {name!r}: |gain| {abs(unit.gain):g} "
                    f"is outside the bounds [{bounds.low:g}, {bounds.high:g}]"))
        bounds = parameters.limit
        if bounds is not None and name in outputs:
            entry, params = outputs[name]
            limit = getattr(params, "limit", None)
            if entry.name not in LIMITED_FUNCTIONS or limit is None:
                if strict:
                    problems.append(located.problem(
                        path, f"unit {name!r} has no output limit to reorganise (a limit of "
                        f"one of: {', '.join(LIMITED_FUNCTIONS)})"))
            elif not bounds.low <= (limit[1] - limit[0]) / 2 <= bounds.high:
                problems.append(located.problem(
                    (*root, "parameters", "limit"), f"unit {name!r}: the half-width "
                    f"{(limit[1] - limit[0]) / 2:g} of its limit is outside the bounds "
                    f"[{bounds.low:g}, {bounds.high:g}]"))
        bounds = parameters.weights
        if bounds is not None:
            if not unit.perception.signals and strict:
                problems.append(located.problem(path, f"unit {name!r} perceives no signals "
                                                "whose weights could reorganise"))
            for signal, weight in unit.perception.signals.items():
                if not bounds.low <= weight <= bounds.high:
                    problems.append(located.problem(
                        (*root, "parameters", "weights"), f"unit {name!r}: the weight "
                        f"{weight:g} of {signal} is outside the bounds [{bounds.low:g}, "
                        f"{bounds.high:g}]"))


def _check_perceptual_wiring(loaded: LoadedSpec, problems: list[Problem]) -> tuple[str, ...]:
    """Check the units each input function perceives; return the bottom-up perception order."""
    spec = loaded.spec
    sources = {name: _unit_sources(loaded, name, [(("units", name, "perception", "units", s), s)
                                                  for s in unit.perception.units], problems)
               for name, unit in spec.units.items()}
    return tuple(_depth_first(sources, "perceptions", loaded.located, problems))


def _unit_sources(loaded: LoadedSpec, name: str, reads: list[tuple[tuple, str]],
                  problems: list[Problem]) -> dict[str, tuple]:
    """The existing units among ``reads`` (name -> key path); unknown names and self are problems."""
    names = list(loaded.spec.units)
    found: dict[str, tuple] = {}
    for path, source in reads:
        if source not in loaded.spec.units:
            problems.append(loaded.located.problem(path, f"unknown unit {source!r}"
                            + allowed(n for n in names if n != name)))
        elif source == name:
            problems.append(loaded.located.problem(path, "a unit cannot read its own output"
                            if path[2] != "perception" else "a unit cannot perceive itself"))
        else:
            found.setdefault(source, path)
    return found


def _depth_first(sources: dict[str, dict[str, tuple]], what: str, located: Any,
                 problems: list[Problem]) -> list[str]:
    """Every unit after its sources, in file order; each cycle is one problem.

    A depth-first walk with an explicit stack (no recursion), so a chain of units as long as
    the size cap allows is ordered like a short one.
    """
    order: list[str] = []
    done: set[str] = set()
    reported: set[str] = set()
    for root in sources:
        if root in done:
            continue
        path: list[str] = [root]  # the units being visited, outermost first
        on_path: dict[str, int] = {root: 0}
        pending = [iter(sources[root])]
        while pending:
            source = next(pending[-1], None)
            if source is None:  # every source of path[-1] visited: it comes next
                name = path.pop()
                del on_path[name]
                pending.pop()
                done.add(name)
                order.append(name)
            elif source in on_path:
                cycle = path[on_path[source]:] + [source]
                if not reported & set(cycle):
                    problems.append(located.problem(sources[cycle[0]][cycle[1]],
                                    f"{what} form a cycle: " + " -> ".join(cycle)))
                    reported.update(cycle)
            elif source not in done:
                on_path[source] = len(path)
                path.append(source)
                pending.append(iter(sources[source]))
    return order


def _check_env(loaded: LoadedSpec, provider: PerceptionProvider | None,
               problems: list[Problem]) -> EnvInfo | None:
    spec, located = loaded.spec, loaded.located
    try:
        info = env_info(spec.env)
    except EnvError as exc:
        key = ("env", "id") if isinstance(exc, EnvIdError) else ("env", "kwargs")
        problems.append(located.problem(key, str(exc)))
        return None
    meanings = info.action_meanings
    actuator = spec.actuator
    launch_action = actuator.launch.action or (provider.launch_action if provider else None)
    checks: list[tuple[tuple, str | None]] = []
    if actuator.axes is None:
        checks += [(("actuator", "positive"), actuator.positive),
                   (("actuator", "negative"), actuator.negative),
                   (("actuator", "neutral"), actuator.neutral)]
    if (provider is not None and launch_requested(actuator.launch, provider)
            and launch_action is not None):
        checks.append((("actuator", "launch", "action"), launch_action))
        if actuator.launch.between is not None:
            checks.append((("actuator", "launch", "between"), actuator.launch.between))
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
                            provider: PerceptionProvider, signals: Mapping[str, str],
                            problems: list[Problem]) -> None:
    reserved = [name for name in signals if is_reserved_signal(name)]
    if reserved:
        problems.append(loaded.located.problem(("perception", "plugin"),
                        f"{_plugin_label(registry, provider)} declares the reserved core "
                        f"signal{'s' if len(reserved) > 1 else ''} "
                        f"{', '.join(map(repr, reserved))}: press_rate and press_rate_<axis> are "
                        "the actuator's, episode_step and episode_frame the core's clocks (new after "
                        "0.1.0); "
                        "the plugin must rename them"))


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
def _game_key(name: str) -> str:
    return name.lower().replace("_", "").replace("-", "")


def _check_game(loaded: LoadedSpec, provider: PerceptionProvider,
                problems: list[Problem]) -> None:
    """Refuse a perception written for other games (its ``games``; empty: any game)."""
    games = tuple(provider.games)
    env_id = loaded.spec.env.id
    game = ale_game(env_id)
    if not games or env_id in games or (game is not None and _game_key(game) in
                                        {_game_key(g) for g in games}):
        return
    problems.append(loaded.located.problem(("perception", "plugin"), f"perception "
                    f"'{provider.name}' is written for other games, not "
                    f"{f'{game} ({env_id})' if game else env_id}" + allowed(games)))


def load_checked_spec(path: str | Path, registry: PluginRegistry | None = None) -> CheckedSpec:
    """Load, validate and cross-check a spec file; raises :class:`~pct_core.errors.SpecError`."""
    return check_spec(load_spec(path), registry if registry is not None else load_plugins())
