"""Breakout and Pong are played by the same PCT tree: only the signals, numbers and top differ.

The paper's claim: both games are played by one four-level tree (distance, direction,
position, press). What is game-specific (Breakout's aim: where on the paddle to meet the
ball; Pong's shot choice; the paper controller's move-direction comparator) sits *above* it,
as units whose outputs enter the tree's references by fan-in sums.

:func:`tree_shape` reduces a hierarchy spec to what makes its shared tree: the tree's units in
level order with, per unit, its output-function kind, whether it is limited, and which tree
units its reference reads (levels counted inside the tree), the level of the actuator's input,
and whether every other unit is above the tree (no tree unit's output feeds it).
"""

from __future__ import annotations

from pathlib import Path

import pytest

from pct_core.spec.load import load_spec
from pct_core.spec.model import HierarchySpec

HIERARCHIES = Path(__file__).resolve().parents[1] / "hierarchies"
TREE = ("distance", "direction", "position", "press")
"""The paper's four levels, the same units in every shipped hierarchy."""


def _reads(unit) -> set[str]:
    """Units whose outputs a unit reads: its reference's and its output function's sources."""
    names = set(unit.reference.unit_weights())
    for value in unit.output.params.values():
        for item in value if isinstance(value, list) else [value]:
            if isinstance(item, dict):
                names |= set(item.get("units", {})) | ({item["unit"]} if "unit" in item else set())
    return names


def tree_shape(spec: HierarchySpec, tree: tuple[str, ...] = TREE) -> dict:
    """The shape of a hierarchy's shared tree, independent of signals, gains, limits and top."""
    units = spec.units
    missing = [name for name in tree if name not in units]
    if missing:
        return {"missing": missing}
    inside = {name: sorted(_reads(units[name]) & set(tree)) for name in tree}
    levels: dict[str, int] = {}

    def level(name: str) -> int:
        if name not in levels:
            levels[name] = 1 + max((level(s) for s in inside[name]), default=0)
        return levels[name]

    shape = []
    for name in sorted(tree, key=level):
        unit = units[name]
        shape.append({
            "level": level(name),
            "name": name,
            "output": unit.output.function,
            "limited": unit.output.limit is not None,
            "reads": inside[name],
        })
    top = sorted(name for name in units if name not in tree)
    below_the_top = sorted(name for name in top if _reads(units[name]) & set(tree))
    actuator_input = spec.actuator.input or list(units)[-1]
    return {"units": shape,
            "actuator_input_level": level(actuator_input) if actuator_input in tree else None,
            "top_units_fed_by_the_tree": below_the_top}


def load(name: str) -> HierarchySpec:
    return load_spec(HIERARCHIES / name).spec


def test_breakout_and_pong_have_the_same_tree():
    assert tree_shape(load("pong.yaml")) == tree_shape(load("breakout.yaml"))


def test_the_shared_tree_is_the_papers_four_levels():
    shape = tree_shape(load("breakout.yaml"))
    assert [u["name"] for u in shape["units"]] == ["distance", "direction", "position", "press"]
    assert [u["level"] for u in shape["units"]] == [1, 2, 3, 4]
    assert [u["reads"] for u in shape["units"]] == [[], ["distance"], ["direction"], ["position"]]
    assert shape["actuator_input_level"] == 4
    assert shape["top_units_fed_by_the_tree"] == []


@pytest.mark.parametrize("name", sorted(p.name for p in HIERARCHIES.glob("*.yaml")
                                         if p.name != "bench.yaml"))  # (the manifest)
def test_every_shipped_hierarchy_has_the_shared_tree(name):
    """pong.yaml, pong-v5.yaml, breakout-paper.yaml, pong-paper.yaml, ...: one tree for all."""
    assert tree_shape(load(name)) == tree_shape(load("breakout.yaml")), name


def test_breakouts_aim_sits_above_the_tree_and_feeds_its_references():
    spec = load("breakout.yaml")
    top = [name for name in spec.units if name not in TREE]
    assert "aim" in top
    assert spec.units["distance"].reference.unit_weights() == {"aim": -1.0}
    assert spec.units["position"].reference.unit_weights() == {"direction": 1.0, "aim": -1.0}


def test_tree_shape_sees_a_different_wiring():
    spec = load("pong.yaml")
    data = spec.model_dump()
    data["units"]["position"]["reference"]["units"] = {"distance": 1.0, "contact": 1.0}  # skip
    # the direction level
    assert tree_shape(HierarchySpec.model_validate(data)) != tree_shape(spec)
    data = spec.model_dump()
    data["units"]["direction"]["output"] = {"function": "integrator"}
    assert tree_shape(HierarchySpec.model_validate(data)) != tree_shape(spec)
    data = spec.model_dump()
    data["units"]["top"] = {"perception": "paddle_y", "reference": {"unit": "press"}}
    assert tree_shape(HierarchySpec.model_validate(data)) != tree_shape(spec)  # not above it
    data = spec.model_dump()
    del data["units"]["direction"]
    data["units"]["position"]["reference"] = {"unit": "distance"}
    assert tree_shape(HierarchySpec.model_validate(data)) == {"missing": ["direction"]}
