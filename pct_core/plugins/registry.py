"""Discover perception plugins through the ``pctagent`` entry-point group.

Every plugin, built-in or third-party, is found the same way: an entry point
in the ``pctagent`` group whose value is a module (or object) implementing the
hooks in :mod:`pct_core.api`. A plugin that fails to import (any exception, or
``SystemExit``, e.g. a module that calls ``parse_args()`` at import), or that
implements a hook name that does not exist (``check_pending``), is recorded as
a :class:`PluginFailure` and left out; the other plugins keep working. What a
plugin prints while it is imported is held back, and shown only if it loads.

Names are first come, first served, in a fixed order: the pctagent
distribution's own plugins first, then the others by entry-point name and
distribution. A plugin whose entry-point name, or one of whose perception
names, is already taken is a failure ("already provided by ..."), so a third
party can never displace a built-in perception.

``PCTAGENT_DISABLE_PLUGIN_AUTOLOAD=1`` loads only the plugins of the pctagent
distribution itself; ``PCTAGENT_PLUGINS=name,...`` then enables chosen
third-party entry points by name.
"""

from __future__ import annotations

import contextlib
import importlib.metadata as metadata
import io
import math
import os
import sys
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any

import pluggy
from pydantic import BaseModel

from pct_core import api
from pct_core.api import ForwardModelEntry, PerceptionProvider
from pct_core.control.functions import (
    FunctionParams,
    FunctionRegistry,
    OutputFunctionEntry,
    builtin_functions,
)
from pct_core.errors import exception_line
from pct_core.limits import EpisodeTimeout, TimeLimits, Watchdog

ENTRY_POINT_GROUP = "pctagent"
OWN_DISTRIBUTION = "pctagent"
DISABLE_AUTOLOAD_ENV = "PCTAGENT_DISABLE_PLUGIN_AUTOLOAD"
ENABLE_ENV = "PCTAGENT_PLUGINS"


@dataclass(frozen=True)
class PluginInfo:
    """A loaded plugin: its entry-point name, distribution and what it provides."""

    name: str
    distribution: str
    version: str
    providers: tuple[PerceptionProvider, ...]
    functions: tuple[OutputFunctionEntry, ...] = ()
    """Output functions from the ``pct_register_functions`` hook."""
    forward_models: tuple[ForwardModelEntry, ...] = ()
    """Forward models from the ``pct_register_forward_models`` hook."""


@dataclass(frozen=True)
class PluginFailure:
    """A plugin that could not be used, and why (one line)."""

    name: str
    distribution: str
    reason: str


@dataclass
class PluginRegistry:
    """The plugins found in this environment; one instance per command, no globals."""

    plugins: list[PluginInfo] = field(default_factory=list)
    failures: list[PluginFailure] = field(default_factory=list)
    skipped: list[str] = field(default_factory=list)

    @property
    def providers(self) -> dict[str, PerceptionProvider]:
        """Perception providers by name, from every loaded plugin."""
        return {p.name: p for info in self.plugins for p in info.providers}

    @property
    def functions(self) -> FunctionRegistry:
        """The built-in output functions, then every loaded plugin's."""
        registry = builtin_functions()
        for info in self.plugins:
            for entry in info.functions:
                registry.register(entry)
        return registry

    @property
    def forward_models(self) -> dict[str, ForwardModelEntry]:
        """Forward models by name, from every loaded plugin."""
        return {m.name: m for info in self.plugins for m in info.forward_models}

    def provider_owner(self, name: str) -> PluginInfo | None:
        for info in self.plugins:
            if any(p.name == name for p in info.providers):
                return info
        return None


IMPORT_SECONDS_ENV = "PCTAGENT_PLUGIN_IMPORT_SECONDS"
"""Seconds a plugin's module may take to import before it is given up (default 60)."""
DEFAULT_IMPORT_SECONDS = 60.0


def plugin_import_seconds() -> float:
    """The import time limit of a plugin: ``PCTAGENT_PLUGIN_IMPORT_SECONDS``, else 60 s (a
    value that is not a positive number is ignored)."""
    try:
        value = float(os.environ.get(IMPORT_SECONDS_ENV, DEFAULT_IMPORT_SECONDS))
    except ValueError:
        return DEFAULT_IMPORT_SECONDS
    return value if math.isfinite(value) and value > 0 else DEFAULT_IMPORT_SECONDS


def _autoload_disabled() -> bool:
    return os.environ.get(DISABLE_AUTOLOAD_ENV, "").strip().lower() not in ("", "0", "false", "no")


def _explicitly_enabled() -> set[str]:
    return {n.strip() for n in os.environ.get(ENABLE_ENV, "").split(",") if n.strip()}


def _distribution(ep: metadata.EntryPoint) -> tuple[str, str]:
    dist = ep.dist
    return (dist.name, dist.version) if dist is not None else ("?", "?")


def load_order(entry_points: list[metadata.EntryPoint]) -> list[metadata.EntryPoint]:
    """The pctagent distribution's entry points first, then the others; each by name."""
    return [ep for ep, _ in _in_load_order(entry_points)]


def _in_load_order(entry_points: list[metadata.EntryPoint]
                   ) -> list[tuple[metadata.EntryPoint, tuple[str, str]]]:
    """Each entry point with its distribution's (name, version), in :func:`load_order` (a
    distribution's metadata is read once: it is a file to parse)."""
    named = [(ep, _distribution(ep)) for ep in entry_points]

    def key(item: tuple[metadata.EntryPoint, tuple[str, str]]) -> tuple[bool, str, str, str]:
        ep, (dist_name, _) = item
        return dist_name != OWN_DISTRIBUTION, ep.name, dist_name, ep.value
    return sorted(named, key=key)


def load_plugins(entry_points: list[metadata.EntryPoint] | None = None) -> PluginRegistry:
    """Load every plugin registered in the entry-point group (or the given entry points)."""
    registry = PluginRegistry()
    if entry_points is None:
        entry_points = list(metadata.entry_points(group=ENTRY_POINT_GROUP))
    no_autoload = _autoload_disabled()
    enabled = _explicitly_enabled()
    seen: dict[str, tuple[str, str]] = {}
    for ep, (dist_name, version) in _in_load_order(entry_points):
        if ep.name in seen:
            if seen[ep.name] != (dist_name, ep.value):  # not just the same one listed twice
                first = seen[ep.name][0]
                registry.failures.append(PluginFailure(ep.name, dist_name, f"plugin name "
                                         f"'{ep.name}' is already provided by distribution "
                                         f"{first}; this one is left out"))
            continue
        seen[ep.name] = (dist_name, ep.value)
        if no_autoload and dist_name != OWN_DISTRIBUTION and ep.name not in enabled:
            registry.skipped.append(ep.name)
            continue
        info_or_failure = _load_one(ep, dist_name, version, registry)
        if isinstance(info_or_failure, PluginFailure):
            registry.failures.append(info_or_failure)
        else:
            registry.plugins.append(info_or_failure)
    return registry


class PluginError(Exception):
    """A plugin object cannot be used: a hook that does not exist, or a failing hook (one line)."""


def _manager(plugin: object, name: str) -> pluggy.PluginManager:
    """A plugin manager holding only ``plugin``, its hook names checked (``check_pending``)."""
    manager = pluggy.PluginManager(api.PROJECT_NAME)
    manager.add_hookspecs(api)
    try:
        manager.register(plugin, name=name)
        manager.check_pending()
    except (pluggy.PluginValidationError, ValueError) as exc:
        raise PluginError(exception_line(exc)) from None
    return manager


def _kind_of(value: object) -> str:
    return type(value).__name__


def _strings(value: object) -> bool:
    return isinstance(value, (list, tuple)) and all(isinstance(v, str) for v in value)


def provider_problem(provider: PerceptionProvider) -> str | None:
    """What is wrong with a registered provider's fields (None: nothing), in one line.

    The dataclass does not check its fields' types, and a wrong one (``signals`` as a list)
    would fail far away, in ``pct plugins`` or in the middle of a run; so the registration
    is refused here, naming the field and what it must be.
    """
    name = provider.name
    if not isinstance(name, str) or not name:
        return f"a perception's name must be a non-empty string, got {name!r}"
    checks: tuple[tuple[str, bool, str], ...] = (
        ("signals", isinstance(provider.signals, Mapping) and all(
            isinstance(k, str) and isinstance(v, str) for k, v in provider.signals.items()),
         "a mapping of signal name -> description (both strings)"),
        ("factory", callable(provider.factory), "callable (params, env) -> perceiver"),
        ("params_model", provider.params_model is None or (
            isinstance(provider.params_model, type) and issubclass(provider.params_model,
                                                                   BaseModel)),
         "None or a pydantic model class"),
        ("description", isinstance(provider.description, str), "a string"),
        ("launch_action", provider.launch_action is None or isinstance(provider.launch_action,
                                                                        str),
         "None or an action meaning such as 'FIRE'"),
        ("launch_signal", provider.launch_signal is None or isinstance(provider.launch_signal,
                                                                        str),
         "None or a signal name"),
        ("extra", isinstance(provider.extra, Mapping), "a mapping"),
        ("requires_obs_type", provider.requires_obs_type in (None, "rgb", "grayscale"),
         "None, 'rgb' or 'grayscale'"),
        ("games", _strings(provider.games), "a tuple of game names"),
        ("signals_for", provider.signals_for is None or callable(provider.signals_for),
         "None or callable (params) -> signals"),
        ("states", isinstance(provider.states, Mapping) and all(
            isinstance(k, str) and isinstance(v, str) for k, v in provider.states.items()),
         "a mapping of state kind -> description (both strings)"),
    )
    for field_name, ok, wanted in checks:
        if not ok:
            value = getattr(provider, field_name)
            return (f"perception {name!r}: {field_name} must be {wanted}, got "
                    f"{_kind_of(value)} {value!r:.60}")
    return None


def function_problem(entry: OutputFunctionEntry) -> str | None:
    """What is wrong with a registered output function's fields (None: nothing), in one line."""
    if not isinstance(entry.name, str) or not entry.name:
        return f"an output function's name must be a non-empty string, got {entry.name!r}"
    if not isinstance(entry.summary, str):
        return f"output function {entry.name!r}: summary must be a string, got {_kind_of(entry.summary)}"
    if not (isinstance(entry.params, type) and issubclass(entry.params, FunctionParams)):
        return (f"output function {entry.name!r}: params must be a FunctionParams subclass, got "
                f"{entry.params!r:.60}")
    if not callable(entry.factory):
        return f"output function {entry.name!r}: factory must be callable, got {_kind_of(entry.factory)}"
    return None


def forward_model_problem(entry: ForwardModelEntry) -> str | None:
    """What is wrong with a registered forward model's fields (None: nothing), in one line."""
    name = entry.name
    if not isinstance(name, str) or not name:
        return f"a forward model's name must be a non-empty string, got {name!r}"
    checks: tuple[tuple[str, bool, str], ...] = (
        ("summary", isinstance(entry.summary, str), "a string"),
        ("state", isinstance(entry.state, str) and bool(entry.state), "a state kind (a string)"),
        ("factory", callable(entry.factory), "callable (params, env) -> forward model"),
        ("params_model", entry.params_model is None or (
            isinstance(entry.params_model, type) and issubclass(entry.params_model, BaseModel)),
         "None or a pydantic model class"),
    )
    for field_name, ok, wanted in checks:
        if not ok:
            value = getattr(entry, field_name)
            return (f"forward model {name!r}: {field_name} must be {wanted}, got "
                    f"{_kind_of(value)} {value!r:.60}")
    return None


def _collect(manager: pluggy.PluginManager, hook: str, kind: type,
             problem: Callable[[Any], str | None]) -> tuple:
    """Call a ``register`` hook; return what it registered, each checked to be a well-formed
    ``kind`` (``problem`` says what is wrong with one)."""
    items: list = []

    def register(item: object) -> None:
        if not isinstance(item, kind):
            raise TypeError(f"register() takes a {kind.__name__}, got {type(item).__name__}")
        items.append(item)

    try:
        getattr(manager.hook, hook)(register=register)
    except (Exception, SystemExit) as exc:  # the plugin's own code failed
        raise PluginError(f"{hook} failed: {exception_line(exc)}") from None
    for item in items:
        wrong = problem(item)
        if wrong is not None:
            raise PluginError(f"{hook} registered a bad {kind.__name__}: {wrong}")
    return tuple(items)


PERCEPTIONS_HOOK = ("pct_register_perceptions", PerceptionProvider, provider_problem)
FUNCTIONS_HOOK = ("pct_register_functions", OutputFunctionEntry, function_problem)
FORWARD_MODELS_HOOK = ("pct_register_forward_models", ForwardModelEntry, forward_model_problem)
"""Each ``register`` hook with the kind it registers and the check of one registered item."""


def providers_of(plugin: object, name: str) -> tuple[PerceptionProvider, ...]:
    """Register one plugin object with pluggy, check its hooks, and collect its providers.

    Raises :class:`PluginError` when a hook name is unknown (``check_pending``) or
    ``pct_register_perceptions`` fails or registers something that is not a provider.
    """
    return _collect(_manager(plugin, name), *PERCEPTIONS_HOOK)


def functions_of(plugin: object, name: str) -> tuple[OutputFunctionEntry, ...]:
    """The output functions one plugin registers through ``pct_register_functions``."""
    return _collect(_manager(plugin, name), *FUNCTIONS_HOOK)


def forward_models_of(plugin: object, name: str) -> tuple[ForwardModelEntry, ...]:
    """The forward models one plugin registers through ``pct_register_forward_models``."""
    return _collect(_manager(plugin, name), *FORWARD_MODELS_HOOK)


def _load_one(ep: metadata.EntryPoint, dist_name: str, version: str,
              registry: PluginRegistry) -> PluginInfo | PluginFailure:
    out, err = io.StringIO(), io.StringIO()
    limit = TimeLimits(plugin_import_seconds(), None)
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err), \
                Watchdog(limit, lambda: 0, step_name="importing it", step_option=None):
            plugin = ep.load()
    except EpisodeTimeout as exc:  # a module that blocks at import: that plugin fails, alone
        return PluginFailure(ep.name, dist_name, f"failed to import {ep.value}: {exc} (set it "
                             f"with {IMPORT_SECONDS_ENV})")
    except (Exception, SystemExit) as exc:  # any import-time failure is that plugin's, not ours
        said = err.getvalue().strip().splitlines() or out.getvalue().strip().splitlines()
        said_text = f" (it printed: {' '.join(said[-1].split())[:120]!r})" if said else ""
        what = (f"it called sys.exit({exc.code!r})" if isinstance(exc, SystemExit)
                else exception_line(exc))
        return PluginFailure(ep.name, dist_name, f"failed to import {ep.value}: {what}{said_text}")
    sys.stdout.write(out.getvalue())
    sys.stderr.write(err.getvalue())
    try:  # one manager for the plugin's three hooks
        manager = _manager(plugin, ep.name)
        providers, functions, models = (_collect(manager, *hook) for hook in (
            PERCEPTIONS_HOOK, FUNCTIONS_HOOK, FORWARD_MODELS_HOOK))
    except PluginError as exc:
        return PluginFailure(ep.name, dist_name, str(exc))
    known = registry.functions
    for entry in functions:
        if entry.name in known:
            return PluginFailure(ep.name, dist_name, f"output function '{entry.name}' is already "
                                 "registered (a built-in or another plugin's)")
        known.register(entry)
    known_models = registry.forward_models
    for model in models:
        if model.name in known_models:
            return PluginFailure(ep.name, dist_name, f"forward model '{model.name}' is already "
                                 "registered by another plugin; this plugin is left out")
        known_models[model.name] = model
    taken = registry.providers
    for provider in providers:
        if provider.name in taken:
            owner = registry.provider_owner(provider.name)
            by = f"plugin '{owner.name}' ({owner.distribution})" if owner else "another plugin"
            return PluginFailure(ep.name, dist_name, f"perception '{provider.name}' is already "
                                 f"provided by {by}; this plugin is left out")
    return PluginInfo(ep.name, dist_name, version, providers, functions, models)
