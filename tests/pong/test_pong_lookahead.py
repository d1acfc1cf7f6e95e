"""Pong's shot margins as a look-ahead of the core, on the real emulator (issue 27).

The forward model ``opponent_margin`` (state ``ball_crossing``, which the Pong perceiver
reports: where the ball will cross and what is known of the opponent) scores each shot by how
many px the opponent would miss it. ``pong.yaml`` and ``pong-v5.yaml`` written with
``lookahead: {shot_margin: {model: opponent_margin, params: {shots: ...}, candidates: ...}}``
play the same actions, step for step, with the same margins as the shipped specs, which read
the perceiver's ``shot_margin_<i>`` (they keep that form: a table look-up the perceiver makes
anyway, where the look-ahead costs a few microseconds a step).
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


def lookahead_form(path) -> tuple[str, dict[str, str]]:
    """The spec with its shots as a look-ahead (moved from perception.params), and each new
    signal's name -> the perceiver's signal it replaces."""
    data = yaml.safe_load(path.read_text(encoding="utf-8"))
    shots = data["perception"]["params"].pop("shots")
    names = [shot.pop("name") for shot in shots]
    data.setdefault("lookahead", {})["shot_margin"] = {  # beside pong-v5.yaml's catch
        "model": "opponent_margin", "params": {"shots": shots},
        "candidates": {n: i for i, n in enumerate(names)}}
    renamed = {f"shot_margin.{name}": f"shot_margin_{i}" for i, name in enumerate(names)}
    units = json.dumps(data["units"])
    for new, old in renamed.items():
        assert f'"{old}"' in units
        units = units.replace(f'"{old}"', f'"{new}"')
    data["units"] = json.loads(units)
    return yaml.safe_dump(data, sort_keys=False), renamed


@pytest.mark.parametrize("name", ["pong.yaml", "pong-v5.yaml"])
def test_the_lookahead_plays_as_the_perceivers_shot_margins(name, tmp_path):
    path = ROOT / "hierarchies" / name
    text, renamed = lookahead_form(path)
    (tmp_path / name).write_text(text, encoding="utf-8")
    specs = [check_spec(load_spec(tmp_path / name), load_plugins()), load_checked_spec(path)]
    assert "shot_margin.middle" in specs[0].lookahead_signals
    assert "shot_margin.middle" not in specs[1].lookahead_signals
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


def test_the_batch_form_scores_as_each_plan_alone():
    from pct_pong.shots import CrossingState, OpponentMarginParams, make_forward_model
    from pct_pong.strategy import OpponentModel

    model = make_forward_model(OpponentMarginParams.model_validate(
        {"shots": [{"offset": 6, "vy": 0}, {"offset": 10, "vy": -2}, {"offset": 12, "vy": 2}]}),
        None)
    state = CrossingState(OpponentModel(1.75, -1.0, 16, 2, 31.0, 192.0, 60), (31, 192),
                          (24.0, 190.0))
    plans = [(0,), (1,), (2,), (3,), (-1,), (2, 0)]
    for top in (10.0, 40.0, 100.5, 185.0, 300.0):
        state.crossing_top = top
        situation = model.situation(state, 1)
        assert model.score_plans(situation, plans) == [model.score(situation, p) for p in plans]
