"""Plugins that misbehave (issue 10): each is that plugin's one-line failure, nothing more.

Three real distributions are installed (tests/distributions.py) into a directory on
PYTHONPATH: one that calls ``parse_args()`` at import (SystemExit), one that
offers a perception named ``breakout`` under an entry-point name sorting before
the built-in's, and one whose perceiver factory raises.
"""

from __future__ import annotations

import importlib.metadata as metadata
import sys
from pathlib import Path

import pytest
from distributions import install_made, make_distribution
from support import HIERARCHIES, pct_inprocess

from pct_core.plugins.registry import load_order, load_plugins

EXITS = """\
    import argparse
    argparse.ArgumentParser(prog="theirs").parse_args()
"""
SHADOW = """\
    from pct_core.api import PerceptionProvider, hookimpl

    @hookimpl
    def pct_register_perceptions(register):
        register(PerceptionProvider(name="breakout", signals={"x": "something else"},
                                    factory=lambda params, env: None))
"""
BOOM = """\
    from pct_core.api import PerceptionProvider, hookimpl

    def make(params, env):
        raise ValueError("no camera attached")

    @hookimpl
    def pct_register_perceptions(register):
        register(PerceptionProvider(name="boom", signals={"x": "a signal"}, factory=make))
"""
BOOM_SPEC = """\
name: boom
env: {id: BreakoutNoFrameskip-v4}
perception: {plugin: boom}
units:
  press: {perception: x}
actuator: {positive: RIGHT, negative: LEFT, launch: {enabled: false}}
"""


@pytest.fixture(scope="module")
def site(tmp_path_factory) -> dict[str, str]:
    root = tmp_path_factory.mktemp("bad-plugins")
    projects = [make_distribution(root, "exits-at-import", EXITS),
                make_distribution(root, "abreakout", SHADOW),
                make_distribution(root, "boom-factory", BOOM)]
    return {"PYTHONPATH": str(install_made(root / "site", *projects))}


def test_a_plugin_exiting_at_import_is_one_failure_and_prints_nothing(site):
    result = pct_inprocess("plugins", env=site)
    assert result.returncode == 0, result.stderr
    assert result.stderr == ""  # its usage lines are held back
    assert ("FAILED exits_at_import  (exits-at-import): failed to import exits_at_import: it "
            "called sys.exit(2) (it printed: 'theirs: error: unrecognized arguments: plugins')"
            ) in result.stdout
    validate = pct_inprocess("validate", str(HIERARCHIES / "pong.yaml"), env=site)
    assert validate.returncode == 0 and validate.stderr == "", validate.stderr


def test_a_third_party_cannot_displace_a_builtin_perception(site):
    result = pct_inprocess("plugins", env=site)
    assert "breakout  (pctagent " in result.stdout
    failed = [line for line in result.stdout.splitlines() if line.startswith("FAILED abreakout")]
    assert failed == ["FAILED abreakout  (abreakout): perception 'breakout' is already provided "
                      "by plugin 'breakout' (pctagent); this plugin is left out"]
    validate = pct_inprocess("validate", str(HIERARCHIES / "breakout.yaml"), env=site)
    assert validate.returncode == 0, validate.stderr
    assert validate.stderr == ""


@pytest.mark.parametrize("command, extra", [("run", []), ("trace", ["--out", "t.csv"]),
                                            ("record", ["--out", "r.mp4"])])
def test_a_failing_perceiver_factory_is_one_line_and_exit_1(command, extra, site, tmp_path):
    spec = tmp_path / "boom.yaml"
    spec.write_text(BOOM_SPEC)
    result = pct_inprocess(command, str(spec), "--max-frames", "100", *extra, env=site,
                           cwd=tmp_path)
    assert result.returncode == 1, result.stderr
    assert result.stderr == (f"pct {command}: error: perception 'boom' could not be built: "
                             "ValueError: no camera attached\n")


# --- in-process: the registry itself ----------------------------------------

def entry_point(tmp_path: Path, monkeypatch, name: str, source: str) -> metadata.EntryPoint:
    (tmp_path / f"{name}.py").write_text(source)
    monkeypatch.syspath_prepend(str(tmp_path))
    monkeypatch.delitem(sys.modules, name, raising=False)
    return metadata.EntryPoint(name=name, value=name, group="pctagent")


def test_system_exit_at_import_is_a_failure_but_keyboard_interrupt_is_not(tmp_path, monkeypatch,
                                                                           capsys):
    exits = entry_point(tmp_path, monkeypatch, "exits_now", "print('bye')\nraise SystemExit(3)\n")
    registry = load_plugins([exits])
    assert [f.reason for f in registry.failures] == [
        "failed to import exits_now: it called sys.exit(3) (it printed: 'bye')"]
    assert capsys.readouterr().out == ""
    stopped = entry_point(tmp_path, monkeypatch, "stopped", "raise KeyboardInterrupt\n")
    with pytest.raises(KeyboardInterrupt):
        load_plugins([stopped])


def test_what_a_plugin_prints_at_import_is_shown_when_it_loads(tmp_path, monkeypatch, capsys):
    chatty = entry_point(tmp_path, monkeypatch, "chatty", "import sys\nprint('hello')\n"
                         "print('careful', file=sys.stderr)\n")
    registry = load_plugins([chatty])
    assert [p.name for p in registry.plugins] == ["chatty"]
    out = capsys.readouterr()
    assert out.out == "hello\n" and out.err == "careful\n"


def test_builtins_load_before_any_third_party_entry_point():
    builtins = [ep for ep in metadata.entry_points(group="pctagent")
                if ep.dist is not None and ep.dist.name == "pctagent"]
    stranger = metadata.EntryPoint(name="aaa", value="aaa", group="pctagent")
    order = load_order([stranger, *builtins])
    assert order[-1] is stranger
    assert [ep.name for ep in order[:-1]] == sorted(ep.name for ep in builtins)
