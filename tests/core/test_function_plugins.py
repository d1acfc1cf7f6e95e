"""Output functions from a real installed plugin (the docs/graph.md example), and a clash.

The plugin module is the Python block of docs/graph.md's "Output functions from a
plugin" section, so the documented example is the tested one.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest
from distributions import install_made, make_distribution
from support import ROOT, pct_inprocess

GRAPH_DOC = ROOT / "docs" / "graph.md"


def documented_plugin() -> str:
    section = GRAPH_DOC.read_text().split("### Output functions from a plugin", 1)[1]
    return re.search(r"```python\n(.*?)```", section, re.S).group(1)


@pytest.fixture(scope="module")
def site(tmp_path_factory) -> Path:
    root = tmp_path_factory.mktemp("function-plugins")
    example = make_distribution(root, "dead-zone-functions", documented_plugin())
    clash = make_distribution(root, "clashing-functions", """\
        from pct_core.api import OutputFunctionEntry, hookimpl
        from pct_core.control.functions import SignParams
        from pct_core.control.units import Sign

        @hookimpl
        def pct_register_functions(register):
            register(OutputFunctionEntry("sign", "a second sign", SignParams,
                                         lambda p, c: Sign(p.dead_band)))
        """)
    return install_made(root / "site", example, clash)


def env(site: Path) -> dict[str, str]:
    return {"PYTHONPATH": str(site)}


def spec_with(tmp_path: Path, output: str) -> Path:
    text = (ROOT / "hierarchies" / "breakout.yaml").read_text()
    text = text.replace("    output: {function: proportional, limit: [-2.0, 2.0]}",
                        f"    output: {output}", 1)
    assert output in text
    path = tmp_path / "spec.yaml"
    path.write_text(text)
    return path


def test_plugin_functions_are_listed_and_a_clash_fails_that_plugin_only(site):
    result = pct_inprocess("plugins", env=env(site))
    assert result.returncode == 0, result.stderr
    assert "output function 'dead_zone': gain*error, 0 near 0." in result.stdout
    assert ("FAILED clashing_functions  (clashing-functions): output function 'sign' is already "
            "registered") in result.stdout


def test_a_spec_uses_a_plugin_function_and_its_parameters_are_checked(site, tmp_path):
    good = spec_with(tmp_path, "{function: dead_zone, width: 0.25}")
    result = pct_inprocess("run", str(good), "--max-frames", "1500", env=env(site))
    assert result.returncode == 0, result.stderr
    assert "score" in result.stdout
    bad = spec_with(tmp_path, "{function: dead_zone, width: -1}")
    result = pct_inprocess("validate", str(bad), env=env(site))
    assert result.returncode == 2
    line = result.stderr.strip().splitlines()[0]
    assert re.match(rf"{re.escape(str(bad))}:\d+: units\.position\.output\.width: -1 is out of "
                    r"range \(allowed: at least 0", line), line
    assert "Traceback" not in result.stderr
    result = pct_inprocess("validate", str(good))  # without the plugin: the name is unknown
    assert result.returncode == 2 and "invalid value 'dead_zone' (allowed: proportional" in \
        result.stderr
