"""The paper's agent as YAML: the same tree as ours, the paper's equations, and it runs.

``tree_shape`` is the shape function of ``tests/test_tree_shape.py`` (loaded from that file):
the paper's hierarchies must differ from the improved ones only in parameters and perception.
"""

from __future__ import annotations

import importlib.util
import random
from pathlib import Path

import pytest

from pct_core.control.hierarchy import Hierarchy
from pct_core.spec.check import load_checked_spec
from pct_core.spec.load import load_spec

ROOT = Path(__file__).resolve().parents[2]
HIERARCHIES = ROOT / "hierarchies"
PAIRS = [("breakout-paper.yaml", "breakout.yaml"), ("pong-paper.yaml", "pong.yaml")]


def _tree_shape():
    path = ROOT / "tests" / "test_tree_shape.py"
    spec = importlib.util.spec_from_file_location("_shared_tree_shape", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.tree_shape


tree_shape = _tree_shape()


@pytest.mark.parametrize("paper, ours", PAIRS)
def test_the_paper_yaml_has_the_improved_hierarchys_tree(paper, ours):
    assert tree_shape(load_spec(HIERARCHIES / paper).spec) == \
        tree_shape(load_spec(HIERARCHIES / ours).spec)


@pytest.mark.parametrize("paper, ours", PAIRS)
def test_the_paper_yaml_uses_the_papers_gains_and_its_button_integrator(paper, ours):
    spec = load_spec(HIERARCHIES / paper).spec
    assert [u.gain for u in spec.units.values()] == [-1.0, 1.0, 1.0, 1.0]  # k1..k4
    assert spec.units["distance"].reference.value == 0.0  # R1
    assert spec.actuator.press_limit == 2  # release every second frame
    assert spec.perception.plugin.endswith("_paper")


@pytest.mark.parametrize("paper, axis, positive, negative",
                         [("breakout-paper.yaml", "x", "RIGHT", "LEFT"),
                          ("pong-paper.yaml", "y", "LEFT", "RIGHT")])
def test_the_bottom_output_is_four_times_md_and_drives_the_buttons(paper, axis, positive,
                                                                   negative):
    checked = load_checked_spec(HIERARCHIES / paper)
    hierarchy = Hierarchy(checked)
    meanings = checked.env_info.action_meanings
    rng = random.Random(7)

    def signals(md: float, one: float = 0.0) -> dict[str, float]:
        paddle = rng.uniform(10, 150)
        target = paddle + md * rng.uniform(6, 900) if md else paddle + rng.uniform(-5.9, 5.9)
        return {f"paddle_{axis}": paddle, f"target_{axis}": target,
                f"target_d{axis}": target - paddle, "move_direction": md, "one_object": one}

    for md in (1.0, -1.0, 0.0) * 20:
        hierarchy.reset()
        hierarchy.step(signals(md))
        assert hierarchy.units["press"].output == pytest.approx(4 * md, abs=1e-9)
    hierarchy.reset()
    actions = [meanings[hierarchy.step(signals(1.0))] for _ in range(4)]
    assert actions == [positive, "NOOP", positive, "NOOP"]  # the integrator halves the rate
    actions = [meanings[hierarchy.step(signals(-1.0))] for _ in range(3)]
    assert actions == [negative, "NOOP", negative]
    assert meanings[hierarchy.step(signals(0.0))] == "NOOP"
    assert [meanings[hierarchy.step(signals(1.0, one=1.0))] for _ in range(3)] == ["FIRE"] * 3
