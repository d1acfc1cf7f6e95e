"""Pong's shot margins as a look-ahead of the core, on the real emulator (issue 27).

``pong.yaml`` and ``pong-v5.yaml`` now write the shots as ``lookahead: {shot_margin: {model:
opponent_margin, params: {shots: ...}, candidates: ...}}``: the perceiver reports where the
ball will cross and what is known of the opponent (state ``ball_crossing``), and the core
scores each shot. The same spec written the old way (``shots`` in the perception's
parameters, the signals ``shot_margin_<i>``) plays the same actions, step for step, with the
same margins.
"""

from __future__ import annotations

import json

import pytest
import yaml
from support import ROOT

from pct_core.binding.check import check_spec, load_checked_spec
from pct_core.binding.envs import make_env
from pct_core.play.agent import Agent
from pct_core.plugins.registry import load_plugins
from pct_core.spec.load import load_spec

STEPS = 600


def old_form(path) -> tuple[str, dict[str, str]]:
    """The spec as written before ``lookahead:`` (shots in perception.params), and each new
    signal's old name."""
    data = yaml.safe_load(path.read_text(encoding="utf-8"))
    look = data.pop("lookahead")["shot_margin"]
    assert look["model"] == "opponent_margin"
    names = list(look["candidates"])
    assert [look["candidates"][name] for name in names] == list(range(len(names)))
    data["perception"].setdefault("params", {})["shots"] = [
        {"name": name, **shot} for name, shot in zip(names, look["params"]["shots"])]
    renamed = {f"shot_margin.{name}": f"shot_margin_{i}" for i, name in enumerate(names)}
    units = json.dumps(data["units"])
    for new, old in renamed.items():
        assert new in units
        units = units.replace(f'"{new}"', f'"{old}"')
    data["units"] = json.loads(units)
    return yaml.safe_dump(data, sort_keys=False), renamed


@pytest.mark.parametrize("name", ["pong.yaml", "pong-v5.yaml"])
def test_the_lookahead_plays_as_the_perceivers_shot_margins_did(name, tmp_path):
    path = ROOT / "hierarchies" / name
    text, renamed = old_form(path)
    (tmp_path / name).write_text(text, encoding="utf-8")
    specs = [load_checked_spec(path), check_spec(load_spec(tmp_path / name), load_plugins())]
    assert "shot_margin.middle" in specs[0].lookahead_signals and not specs[1].lookahead
    agents = [Agent(spec) for spec in specs]
    envs = [make_env(spec.spec.env) for spec in specs]
    frames = [env.reset(seed=2)[0] for env in envs]
    for agent, frame in zip(agents, frames):
        agent.reset(frame, 2)
    margins = set()
    for _ in range(STEPS):
        actions = [agent.act(frame) for agent, frame in zip(agents, frames)]
        new, old = agents[0].signals, agents[1].signals
        assert actions[0] == actions[1]
        assert [new[n] for n in renamed] == [old[n] for n in renamed.values()]
        assert new["shot_margin.active"] == 1.0
        margins.add(tuple(new[n] for n in renamed))
        steps = [env.step(action) for env, action in zip(envs, actions)]
        frames = [step[0] for step in steps]
        assert not any(step[2] or step[3] for step in steps)
    for env in envs:
        env.close()
    assert len(margins) > 5  # the margins moved with the ball


def test_the_model_reads_the_shot_a_plan_begins_with():
    from pct_pong.shots import CrossingState, OpponentMarginParams, make_forward_model
    from pct_pong.strategy import INFEASIBLE, OpponentModel

    model = make_forward_model(OpponentMarginParams.model_validate(
        {"shots": [{"offset": 6, "vy": 0}, {"offset": 10, "vy": -2}]}), None)
    state = CrossingState(OpponentModel(1.75, -1.0, 16, 2, 31.0, 192.0, 60), (31, 192),
                          (24.0, 190.0))
    state.crossing_top = 100.0
    situation = model.situation(state, 1)
    assert model.score(situation, (1,)) == model.score(situation, (1, 0)) == situation[1]
    assert model.score(situation, (2,)) == model.score(situation, (-1,)) == INFEASIBLE
    state.crossing_top = 10.0  # row 31 at the wall: 10 px above it the paddle cannot reach
    assert model.score(model.situation(state, 1), (1,)) == INFEASIBLE
