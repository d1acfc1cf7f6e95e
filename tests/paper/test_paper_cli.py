"""The paper's hierarchies validate and play on the real emulator through the `pct` command."""

from __future__ import annotations

import pytest
from support import pct_inprocess


def test_the_paper_hierarchies_validate():
    result = pct_inprocess("validate", "hierarchies/breakout-paper.yaml",
                           "hierarchies/pong-paper.yaml")
    assert result.returncode == 0, result.stderr
    assert "perception 'breakout_paper'" in result.stdout
    assert "perception 'pong_paper'" in result.stdout


@pytest.mark.parametrize("game", ["breakout", "pong"])
def test_a_short_run_of_the_paper_hierarchy_exits_0(game):
    result = pct_inprocess("run", f"hierarchies/{game}-paper.yaml", "--max-frames", "3000",
                           "--noop-max", "30", "--seed", "3")
    assert result.returncode == 0, result.stderr
    assert "episode 1: seed 3  score" in result.stdout


def test_the_paper_plugin_is_registered_through_its_entry_point():
    result = pct_inprocess("plugins")
    assert result.returncode == 0, result.stderr
    assert "paper  (pctagent" in result.stdout
    assert "perception 'breakout_paper'" in result.stdout and "one_object" in result.stdout
