"""Switches: units that only route a choice or compare, written with `switch:` (issue 26).

A switch plays exactly as the unit it stands for (same model but its ``kind``, same spec
hash, the same actions on the real emulator), its problems are reported at the keys the file
holds, and drawings show it apart from the control units.
"""

from __future__ import annotations

import pytest
from support import HIERARCHIES

from pct_core.binding.check import load_checked_spec
from pct_core.binding.envs import make_env
from pct_core.errors import SpecError
from pct_core.evaluation.plan import spec_hash
from pct_core.observe.graph import hierarchy_graph, to_mermaid
from pct_core.play.agent import Agent
from pct_core.play.runner import run_episode
from pct_core.spec.load import load_spec, parse_spec
from pct_core.spec.yaml_lines import LocatedData

HEAD = """\
name: switches
env: {id: PongNoFrameskip-v4}
perception: {plugin: pong}
units:
"""
TAIL = """\
  distance:
    perception: paddle_y
    reference: {units: {shot: 10.0, far: 20.0, near: 5.0}, signals: {crossing_y: 1.0}}
    gain: 0.5
actuator: {input: distance, positive: RIGHT, negative: LEFT, dead_band: 1.0}
"""
AS_UNITS = HEAD + """\
  shot:
    perception: 0
    output: {function: choose, scores: [{signal: shot_margin_0}, {signal: shot_margin_1}]}
  far:
    perception: {signals: {ball_x: 1.0}}
    reference: 79.5
    output: sign
  near:
    perception: ball_y
    reference: 100
    gain: -1.0
    output: sign
""" + TAIL
AS_SWITCHES = HEAD + """\
  shot:
    switch: {function: choose, scores: [{signal: shot_margin_0}, {signal: shot_margin_1}]}
  far:
    switch: {compare: {signals: {ball_x: 1.0}}, below: 79.5}
  near:
    switch: {compare: ball_y, above: 100}
""" + TAIL


def _dump(path) -> dict:
    return load_spec(path).spec.model_dump(mode="json", exclude_none=True)


def test_a_switch_is_the_unit_it_stands_for(write_yaml):
    units, switches = _dump(write_yaml(AS_UNITS)), _dump(write_yaml(AS_SWITCHES))
    assert spec_hash(units) == spec_hash(switches)
    kinds = {name: unit.pop("kind", None) for name, unit in switches["units"].items()}
    assert kinds == {"shot": "switch", "far": "switch", "near": "switch", "distance": None}
    assert switches == units


def test_a_switch_plays_the_same_actions_on_the_emulator(write_yaml):
    actions = []
    for text in (AS_UNITS, AS_SWITCHES):
        checked = load_checked_spec(write_yaml(text))
        env = make_env(checked.spec.env)
        played: list[int] = []
        run_episode(env, Agent(checked), seed=3, max_frames=2500,
                    observer=lambda step, frame, action, *rest: played.append(action))
        env.close()
        actions.append(played)
    assert len(set(actions[1])) > 1 and actions[0] == actions[1]


def test_a_dumped_switch_loads_again_with_the_same_hash(write_yaml):
    dumped = _dump(write_yaml(AS_SWITCHES))
    again = parse_spec(LocatedData(dumped, "copy.yaml")).spec.model_dump(mode="json",
                                                                          exclude_none=True)
    assert again == dumped


@pytest.mark.parametrize("old,new,message", [
    ("below: 79.5}", "below: .nan}", ":8: units.far.switch.below: expected a finite number"),
    ("{signals: {ball_x: 1.0}}, below", "{signals: {ball_q: 1.0}}, below",
     ":8: units.far.switch.compare.signals.ball_q: unknown signal 'ball_q'"),
    ("scores: [{signal: shot_margin_0}", "scores: [{signal: nosuch}",
     ":6: units.shot.switch.scores[0].signal: unknown signal 'nosuch'"),
    ("function: choose", "function: integrator",
     ":5: units.shot: switch function is 'integrator', not one that ignores the error "
     "(allowed: choose, selector)"),
    ("above: 100}", "above: 100, below: 3}",
     ":9: units.near: a comparison switch needs compare"),
    ("  near:\n", "  near:\n    gain: 2\n",
     ":9: units.near: a switch has no perception, reference, gain, output"),
    ("compare: ball_y, above: 100", "compare: ball_y, over: 100",
     ":9: units.near: unknown switch key 'over'"),
])
def test_switch_problems_name_the_switch_keys(write_yaml, old, new, message):
    assert old in AS_SWITCHES
    path = write_yaml(AS_SWITCHES.replace(old, new))
    with pytest.raises(SpecError) as caught:
        load_checked_spec(path)
    assert any(message in str(p) for p in caught.value.problems), caught.value.problems


def test_the_drawing_shows_switches_apart(write_yaml):
    graph = hierarchy_graph(load_checked_spec(write_yaml(AS_SWITCHES)))
    switches = sorted(n.title for n in graph.nodes.values() if n.switch)
    assert switches == ["far", "near", "shot"]
    assert graph.nodes["unit_far"].lines[1] == "ball_x < 79.5"
    assert graph.nodes["unit_near"].lines[1] == "ball_y > 100"
    mermaid = to_mermaid(graph)
    assert 'unit_far{{"' in mermaid  # a hexagon
    line = next(text for text in mermaid.splitlines() if text.endswith(" switch"))
    assert set(line.split()[1].split(",")) == {"unit_far", "unit_near", "unit_shot"}


def test_the_shipped_switches_are_written_as_switches():
    units = load_spec(HIERARCHIES / "pong.yaml").spec.units
    kinds = {name: unit.kind for name, unit in units.items()}
    assert [n for n, k in kinds.items() if k == "switch"] == ["lock", "shot", "offset"]
