"""pctagent core: the PCT framework, game-agnostic.

Sub-packages show the architecture:

- :mod:`pct_core.api`: the plugin API (the one module a perception plugin imports);
- :mod:`pct_core.spec`: the YAML format (models, loading with line numbers, checks, docs);
- :mod:`pct_core.control`: control units, output functions, the hierarchy, the actuator, the agent;
- :mod:`pct_core.plugins`: finding and loading plugins through entry points;
- :mod:`pct_core.play`: environments and the episode loop;
- :mod:`pct_core.evaluation`: ``pct eval`` / ``pct report`` (protocols, backends, results);
- :mod:`pct_core.observe`: ``pct record`` / ``trace`` / ``plot`` / ``draw``;
- :mod:`pct_core.commands` and :mod:`pct_core.cli`: the ``pct`` command line;
- :mod:`pct_core.errors`: the one-line errors every part reports;
- :func:`pct_core.load` (:mod:`pct_core.front`): a hierarchy as an agent in your own loop.
"""

from importlib.metadata import PackageNotFoundError, version

from pct_core.api import EnvInfo, Perceiver, PerceptionProvider, hookimpl

try:
    __version__ = version("pctagent")
except PackageNotFoundError:  # running from a source tree that is not installed
    __version__ = "0+unknown"



def load(spec, *, protocol=None):  # type: ignore[no-untyped-def]
    """A hierarchy as an agent for your own gymnasium loop: ``agent = pct_core.load(path)``,
    ``env = agent.make_env()``, ``agent.reset(obs, seed)``, ``agent.act(obs)``. See
    :mod:`pct_core.front` (imported here only when called, so ``import pct_core`` stays light)."""
    from pct_core.front import load as _load

    return _load(spec, protocol=protocol)


__all__ = ["EnvInfo", "PerceptionProvider", "Perceiver", "__version__", "hookimpl", "load"]
