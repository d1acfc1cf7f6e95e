"""The YAML hierarchy format: its models and loading with line numbers (no emulator, no plugins).

- :mod:`~pct_core.spec.model`: the pydantic models, the single source of truth for the format;
- :mod:`~pct_core.spec.yaml_lines` and :mod:`~pct_core.spec.load`: YAML to a validated model,
  every problem one line ``file:line: key: message``;
- :mod:`~pct_core.spec.section_hash`: the hash of a ``reorganisation:`` section that results
  directories record, steady when a release adds a key.

The checks against the installed plugins and the game, and the format's docs, are one layer
up, in :mod:`pct_core.binding`.

The models are re-exported here, so ``from pct_core.spec import HierarchySpec`` (the 0.1 path)
keeps working.
"""

from pct_core.spec.model import (
                                 ActuatorSpec,
                                 EnvKwargs,
                                 EnvSpec,
                                 HierarchySpec,
                                 LaunchSpec,
                                 OutputSpec,
                                 PerceptionInput,
                                 PerceptionPluginSpec,
                                 ReferenceInput,
                                 RunSpec,
                                 UnitSpec,
)

__all__ = ["ActuatorSpec", "EnvKwargs", "EnvSpec", "HierarchySpec", "LaunchSpec", "OutputSpec",
           "PerceptionInput", "PerceptionPluginSpec", "ReferenceInput", "RunSpec", "UnitSpec"]
