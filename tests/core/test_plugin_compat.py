"""Plugins written against the 0.1 API keep working: a frozen copy of the 0.1 Kaboom! example.

``tests/data/kaboom_0_1/`` is the ``docs/examples/kaboom`` distribution exactly as it was in
0.1 (imports from ``pct_core``, no ``requires_obs_type``); it is never edited. It is installed
with pip into its own directory and played through ``pct`` like any third-party plugin.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from distributions import pip_install
from support import ROOT, pct_inprocess

FROZEN = ROOT / "tests" / "data" / "kaboom_0_1"


@pytest.fixture(scope="module")
def site(tmp_path_factory) -> dict[str, str]:
    return {"PYTHONPATH": str(pip_install(tmp_path_factory.mktemp("kaboom_0_1"), FROZEN))}


def test_the_0_1_plugin_is_listed_with_its_version(site):
    result = pct_inprocess("plugins", env=site)
    assert result.returncode == 0, result.stderr
    assert "kaboom  (pct-kaboom-example 0.1.0)" in result.stdout
    assert "FAILED" not in result.stdout


def test_the_0_1_plugin_and_its_yaml_play_unchanged(site):
    spec = FROZEN / "kaboom.yaml"
    assert pct_inprocess("validate", str(spec), env=site).returncode == 0
    result = pct_inprocess("run", str(spec), "--max-frames", "3000", env=site)
    assert result.returncode == 0, result.stderr
    assert "episode 1: seed 0  score" in result.stdout


def test_the_frozen_copy_is_the_0_1_source():
    """Guards the copy against edits: it still imports from the 0.1 path and declares nothing new."""
    source = (FROZEN / "pct_kaboom" / "plugin.py").read_text()
    assert "from pct_core import EnvInfo, PerceptionProvider, hookimpl" in source
    assert "requires_obs_type" not in source
    assert 'version = "0.1.0"' in (FROZEN / "pyproject.toml").read_text()


def test_a_0_1_perceiver_that_refuses_its_frames_fails_in_one_line(site, write_yaml):
    """The 0.1 plugin cannot declare requires_obs_type; its own refusal is still one line, exit 1."""
    spec = (FROZEN / "kaboom.yaml").read_text().replace(
        "repeat_action_probability: 0.0}", "repeat_action_probability: 0.0, obs_type: grayscale}")
    result = pct_inprocess("run", str(write_yaml(spec)), "--max-frames", "100", env=site)
    assert result.returncode == 1
    assert result.stderr.strip() == ("pct run: error: perception 'kaboom' could not be built: "
                                     "ValueError: the Kaboom example perceives RGB frames "
                                     "(obs_type: rgb)")
