"""Breakout and Pong are played by the same PCT tree: only the signals and numbers differ.

:func:`tree_shape` reduces a hierarchy spec to what makes its tree: the units
in level order with, per unit, its output-function kind, its reference kind
(``value`` / ``signal`` / ``unit``) and the level of the unit feeding it, and
the level of the actuator's input. Later YAMLs (``breakout-paper.yaml``,
``pong-paper.yaml``) can be compared with the same function.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from pct_core.spec.load import load_spec
from pct_core.spec.model import HierarchySpec

HIERARCHIES = Path(__file__).resolve().parents[1] / "hierarchies"


def tree_shape(spec: HierarchySpec) -> dict:
    """The shape of a hierarchy's tree, independent of signals, gains and limits."""
    units = spec.units
    levels: dict[str, int] = {}

    def level(name: str) -> int:
        if name not in levels:
            source = units[name].reference.unit
            levels[name] = 1 if source is None else level(source) + 1
        return levels[name]

    order = sorted(units, key=level)
    shape = []
    for name in order:
        unit = units[name]
        ref = unit.reference
        kind = "unit" if ref.unit is not None else "signal" if ref.signal is not None else "value"
        shape.append({
            "level": level(name),
            "name": name,
            "output": unit.output.function,
            "limited": unit.output.limit is not None,
            "reference": kind,
            "fed_by_level": level(ref.unit) if ref.unit is not None else None,
        })
    actuator_input = spec.actuator.input or list(units)[-1]
    return {"units": shape, "actuator_input_level": level(actuator_input)}


def load(name: str) -> HierarchySpec:
    return load_spec(HIERARCHIES / name).spec


def test_breakout_and_pong_have_the_same_tree():
    assert tree_shape(load("pong.yaml")) == tree_shape(load("breakout.yaml"))


def test_the_shared_tree_is_the_papers_four_levels():
    shape = tree_shape(load("breakout.yaml"))
    assert [u["name"] for u in shape["units"]] == ["distance", "direction", "position", "press"]
    assert [u["level"] for u in shape["units"]] == [1, 2, 3, 4]
    assert [u["fed_by_level"] for u in shape["units"]] == [None, 1, 2, 3]
    assert shape["actuator_input_level"] == 4


@pytest.mark.parametrize("name", sorted(p.name for p in HIERARCHIES.glob("*.yaml")))
def test_every_shipped_hierarchy_has_the_shared_tree(name):
    """pong.yaml, pong-v5.yaml, breakout-paper.yaml, pong-paper.yaml, ...: one tree for all."""
    assert tree_shape(load(name)) == tree_shape(load("breakout.yaml")), name


def test_tree_shape_sees_a_different_wiring():
    spec = load("pong.yaml")
    data = spec.model_dump()
    data["units"]["position"]["reference"]["unit"] = "distance"  # skip the direction level
    assert tree_shape(HierarchySpec.model_validate(data)) != tree_shape(spec)
    data = spec.model_dump()
    data["units"]["distance"]["reference"] = {"signal": "target_y"}
    assert tree_shape(HierarchySpec.model_validate(data)) != tree_shape(spec)
