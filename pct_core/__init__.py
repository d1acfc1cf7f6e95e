"""pctagent core: the PCT framework, game-agnostic.

Sub-packages show the architecture:

- :mod:`pct_core.api`: the plugin API (the one module a perception plugin imports);
- :mod:`pct_core.spec`: the YAML format (models, loading with line numbers);
- :mod:`pct_core.control`: control units, output functions, the hierarchy, the actuator
  (importable without the emulator or the plugins);
- :mod:`pct_core.plugins`: finding and loading plugins through entry points;
- :mod:`pct_core.binding`: a spec bound to its plugins and its game (checks, environments,
  the format's docs);
- :mod:`pct_core.play`: the agent, the episode loop, freezes and time limits;
- :mod:`pct_core.evaluation`: ``pct eval`` / ``pct report`` (protocols, backends, results);
- :mod:`pct_core.observe`: ``pct record`` / ``trace`` / ``plot`` / ``draw``;
- :mod:`pct_core.commands` and :mod:`pct_core.cli`: the ``pct`` command line;
- :mod:`pct_core.errors`: the one-line errors every part reports;
- :func:`pct_core.load` (:mod:`pct_core.front`): a hierarchy as an agent in your own loop.
"""

from typing import Any

_PLUGIN_API = ("EnvInfo", "Perceiver", "PerceptionProvider", "hookimpl")
"""Names of :mod:`pct_core.api` also importable from ``pct_core`` (the 0.1 plugin imports)."""


def __getattr__(name: str) -> Any:
    """The plugin API names and ``__version__``, loaded when first asked for: importing a
    part of the framework (``pct_core.control``, the command line) does not load pluggy or
    the package metadata."""
    if name in _PLUGIN_API:
        from pct_core import api

        return getattr(api, name)
    if name == "__version__":
        from importlib.metadata import PackageNotFoundError, version

        try:
            return version("pctagent")
        except PackageNotFoundError:  # running from a source tree that is not installed
            return "0+unknown"
    raise AttributeError(f"module 'pct_core' has no attribute {name!r}")


def load(spec, *, protocol=None):  # type: ignore[no-untyped-def]
    """A hierarchy as an agent for your own gymnasium loop: ``agent = pct_core.load(path)``,
    ``env = agent.make_env()``, ``agent.reset(obs, seed)``, ``agent.act(obs)``. See
    :mod:`pct_core.front` (imported here only when called, so ``import pct_core`` stays light)."""
    from pct_core.front import load as _load

    return _load(spec, protocol=protocol)


__all__ = ["EnvInfo", "PerceptionProvider", "Perceiver", "__version__", "hookimpl", "load"]
