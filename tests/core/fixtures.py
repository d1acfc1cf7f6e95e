"""A tiny in-test perception provider whose signals are set by the test, for hierarchy maths."""

from __future__ import annotations

from pathlib import Path

from pct_core.api import PerceptionProvider
from pct_core.binding.check import CheckedSpec, check_spec
from pct_core.control.hierarchy import Hierarchy
from pct_core.plugins.registry import PluginInfo, PluginRegistry
from pct_core.spec.load import load_spec

SIGNALS = {"a": "test signal a", "b": "test signal b", "go": "1 when a launch is needed"}


class DictPerceiver:
    """Returns whatever signal values the test put in ``values``."""

    def __init__(self, params, env):
        self.values = {"a": 0.0, "b": 0.0, "go": 0.0}

    def reset(self, frame):
        pass

    def perceive(self, frame):
        return dict(self.values)


PROVIDER = PerceptionProvider(name="dict", signals=SIGNALS, factory=DictPerceiver,
                              launch_action="FIRE", launch_signal="go")


def registry() -> PluginRegistry:
    return PluginRegistry(plugins=[PluginInfo("test-plugin", "tests", "0", (PROVIDER,))])


HEADER = """\
name: test
env: {id: BreakoutNoFrameskip-v4}
perception: {plugin: dict}
"""


def checked(tmp_path: Path, body: str) -> CheckedSpec:
    path = tmp_path / "h.yaml"
    path.write_text(HEADER + body, encoding="utf-8")
    return check_spec(load_spec(path), registry())


def hierarchy(tmp_path: Path, body: str) -> Hierarchy:
    return Hierarchy(checked(tmp_path, body))
