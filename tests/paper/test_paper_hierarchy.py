"""The paper's agent as YAML: the same tree as ours, the paper's control above it, and it runs.

``tree_shape`` is the shape function of ``tests/test_tree_shape.py`` (loaded from that file):
below their game-specific tops the paper's hierarchies have the improved ones' tree. Above it
sit the paper's own rules as units: the multi-mode reference (``target``, ``band``), the
move-direction comparator with its dead band (``toward``), Breakout's wall rule (``wall``,
``left_only``, ``move``) and the MD that the paper's loop only updates when the ball moved
(``md``).
"""

from __future__ import annotations

import random
from pathlib import Path

import pytest
from support import load_script

from pct_core.binding.check import load_checked_spec
from pct_core.control.hierarchy import Hierarchy
from pct_core.spec.load import load_spec

ROOT = Path(__file__).resolve().parents[2]
HIERARCHIES = ROOT / "hierarchies"
PAIRS = [("breakout-paper.yaml", "breakout.yaml"), ("pong-paper.yaml", "pong.yaml")]

tree_shape = load_script(ROOT / "tests" / "test_tree_shape.py",
                         "_shared_tree_shape").tree_shape


@pytest.mark.parametrize("paper, ours", PAIRS)
def test_the_paper_yaml_has_the_improved_hierarchys_tree(paper, ours):
    assert tree_shape(load_spec(HIERARCHIES / paper).spec) == \
        tree_shape(load_spec(HIERARCHIES / ours).spec)


@pytest.mark.parametrize("paper, ours", PAIRS)
def test_the_paper_yaml_uses_the_papers_gains_and_its_button_integrator(paper, ours):
    spec = load_spec(HIERARCHIES / paper).spec
    tree = ["distance", "direction", "position", "press"]
    assert [spec.units[name].gain for name in tree] == [-1.0, 1.0, 1.0, 1.0]  # k1..k4
    # e1 = R1 - D with R1 = 0 and D = (target - paddle) + 5 MD: the target and MD come from the
    # units above, through the reference (an input function reads perceptions, not outputs).
    assert spec.units["distance"].reference.unit_weights() == {"target": -1.0, "md": -5.0}
    assert spec.units["direction"].reference.unit_weights() == {"distance": 1.0, "md": -1.0}
    assert spec.units["press"].reference.unit_weights() == {"position": 1.0, "target": -1.0}
    assert spec.actuator.press_limit == 2  # release every second frame
    assert spec.perception.plugin.endswith("_paper")


@pytest.mark.parametrize("paper, phase, line, size, centre, wall", [
    ("breakout-paper.yaml", "ball_descending", "landing_x", "paddle_width", 79.0, True),
    ("pong-paper.yaml", "ball_approaching", "crossing_y", "paddle_height", 114.0, False)])
def test_the_papers_control_is_units_above_the_tree(paper, phase, line, size, centre, wall):
    """Not one signal scaled four times: the comparator, dead band and modes are units."""
    units = load_spec(HIERARCHIES / paper).spec.units
    target = units["target"].output
    assert target.function == "selector" and target.params["by"] == phase
    assert target.params["inputs"][0] == {"value": centre} or target.params["inputs"][0] == centre
    band = units["band"].output
    assert band.function == "selector" and band.params["by"] == phase
    toward = units["toward"]
    assert toward.output.function == "sign" and toward.output.params["dead_band"] == {"unit": "band"}
    assert toward.reference.unit_weights() == {"target": 1.0}
    md = units["md"].output
    assert md.function == "latch" and md.params["trigger"] == "ball_moved" and md.params["track"]
    assert md.params["sample"] == {"unit": "move" if wall else "toward"}
    assert ("wall" in units) == wall
    signals = load_checked_spec(HIERARCHIES / paper).provider.signals
    assert not {"target_x", "target_y", "move_direction", "dead_band"} & set(signals)
    assert {phase, line, size, "ball_moved"} <= set(signals)


@pytest.mark.parametrize("paper, axis, positive, negative",
                         [("breakout-paper.yaml", "x", "RIGHT", "LEFT"),
                          ("pong-paper.yaml", "y", "LEFT", "RIGHT")])
def test_the_bottom_output_is_four_times_md_and_drives_the_buttons(paper, axis, positive,
                                                                   negative):
    checked = load_checked_spec(HIERARCHIES / paper)
    hierarchy = Hierarchy(checked)
    meanings = checked.env_info.action_meanings
    rng = random.Random(7)

    line, phase, size = (("landing_x", "ball_descending", "paddle_width") if axis == "x"
                         else ("crossing_y", "ball_approaching", "paddle_height"))

    def signals(md: float, one: float = 0.0) -> dict[str, float]:
        paddle = rng.uniform(10, 140)  # left of Breakout's wall rule (145)
        target = paddle + md * rng.uniform(6, 900) if md else paddle + rng.uniform(-5.9, 5.9)
        return {f"paddle_{axis}": paddle, line: target, phase: 1.0, size: 16.0,
                "ball_moved": 1.0, "one_object": one}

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
