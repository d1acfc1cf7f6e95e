"""Breakout's catch as a look-ahead of the core, on the real emulator (issue 27).

``breakout-v5.yaml`` writes the catch as ``lookahead: {catch: {model: paddle_response,
...}}``: the perceiver only reports the paddle and the ball (state ``paddle_ball``), and the
core scores rest, RIGHT and LEFT. A spec written the 0.3 way (``catch_chances: true`` and the
signals ``contact_near``, ``catch_rest``, ...) still plays: the two play the same actions,
step for step, with the same numbers; and each score is the best of the plans that begin
with its press, every plan enumerated here. The 0.3 way only knew two steps, so these tests
play breakout-v5.yaml at ``horizon: 2`` with the plain Python kernel, as it was shipped then
(it now looks four steps ahead with the compiled kernel: :func:`two_step_form`).
"""

from __future__ import annotations

import itertools
import sys

from pathlib import Path

import pytest
from support import ROOT

from pct_core.binding.check import check_spec, load_checked_spec
from pct_core.binding.envs import make_env
from pct_core.play.agent import Agent
from pct_core.plugins.registry import load_plugins
from pct_core.spec.load import load_spec

SHIPPED = ROOT / "hierarchies" / "breakout-v5.yaml"
STEPS = 700

SECTION = """\
lookahead:
  # the chance that the paddle meets the ball within two steps, for each press now (each then
  # followed by the best press): the paddle's response to sticky presses (pct_breakout.contact)
  catch:
    model: paddle_response
    candidates: {rest: 0, right: 1, left: -1}
    horizon: 2
"""
OLD_NAMES = {"catch.active": "contact_near", "catch.rest": "catch_rest",
             "catch.right": "catch_right", "catch.left": "catch_left"}


def two_step_form(text: str) -> str:
    """breakout-v5.yaml with the catch it had up to 0.4: two steps, the plain Python kernel."""
    start, end = text.index("lookahead:\n"), text.index("units:\n")
    assert "    horizon: 4\n" in text[start:end]
    return text[:start] + SECTION + text[end:]


@pytest.fixture(scope="module")
def two_step(tmp_path_factory) -> Path:
    """The two-step form of breakout-v5.yaml, written to a file."""
    path = tmp_path_factory.mktemp("two_step") / "breakout-v5.yaml"
    path.write_text(two_step_form(SHIPPED.read_text(encoding="utf-8")), encoding="utf-8")
    return path


def step_all(envs, actions) -> tuple[list, bool]:
    """Each environment stepped with its action: the frames, and whether an episode ended."""
    steps = [env.step(action) for env, action in zip(envs, actions)]
    return [step[0] for step in steps], any(step[2] or step[3] for step in steps)


def old_form(text: str) -> str:
    """breakout-v5.yaml as it was written before ``lookahead:`` (``catch_chances: true``)."""
    assert SECTION in text
    text = text.replace(SECTION, "").replace(
        "    bounces_keep_speed: true", "    catch_chances: true\n    bounces_keep_speed: true")
    for new, old in OLD_NAMES.items():
        assert new in text
        text = text.replace(new, old)
    return text


def compiled_form(text: str) -> str:
    """breakout-v5.yaml with the model's compiled kernel (``kernel: numba``)."""
    assert "    horizon: 2\n" in text
    return text.replace("    horizon: 2\n", "    horizon: 2\n    params: {kernel: numba}\n", 1)


@pytest.fixture(scope="module")
def played(tmp_path_factory, two_step) -> list[tuple[int, int, list[float], list[float], list[float]]]:
    """Each step of both forms from one seed: (action new, action old, catch signals new,
    old, and the best of every enumerated plan for each press)."""
    old_path = tmp_path_factory.mktemp("old") / "breakout-v5-0.3.yaml"
    old_path.write_text(old_form(two_step.read_text(encoding="utf-8")), encoding="utf-8")
    new = load_checked_spec(two_step)
    old = check_spec(load_spec(old_path), load_plugins())
    agents = [Agent(new), Agent(old)]
    envs = [make_env(new.spec.env), make_env(old.spec.env)]
    frames = [env.reset(seed=4)[0] for env in envs]
    for agent, frame in zip(agents, frames):
        agent.reset(frame, 4)
    model = agents[0]._lookaheads[0][0].model
    rows = []
    for _ in range(STEPS):
        actions = [agent.act(frame) for agent, frame in zip(agents, frames)]
        new_signals, old_signals = agents[0].signals, agents[1].signals
        state = agents[0].perceiver.model_state("paddle_ball")
        situation = model.situation(state, 2)
        every = [0.0, 0.0, 0.0] if situation is None else [
            max(model.score(situation, plan) for plan in itertools.product((0, 1, -1), repeat=2)
                if plan[0] == first) for first in (0, 1, -1)]
        rows.append((actions[0], actions[1], [new_signals[n] for n in OLD_NAMES],
                     [old_signals[n] for n in OLD_NAMES.values()], every))
        frames, ended = step_all(envs, actions)
        if ended:
            break
    for env in envs:
        env.close()
    return rows


def test_the_lookahead_plays_the_same_actions_as_catch_chances(played):
    assert len(played) == STEPS
    assert [row[0] for row in played] == [row[1] for row in played]
    assert [row[2] for row in played] == [row[3] for row in played]


def test_the_catch_is_scored_near_contact_and_chosen(played):
    active = [row for row in played if row[2][0] == 1.0]
    assert len(active) > 40
    assert all(0.0 <= value <= 1.0 for row in active for value in row[2][1:])
    assert all(row[2] == [0.0, 0.0, 0.0, 0.0] for row in played if row[2][0] == 0.0)
    assert any(max(row[2][1:]) > min(row[2][1:]) for row in active)  # the presses differ


def test_each_score_is_the_best_of_every_plan_beginning_with_its_press(played):
    assert all(row[2][1:] == row[4] for row in played)


def test_the_compiled_kernel_gives_the_same_chances_bit_for_bit(tmp_path, two_step):
    """``kernel: numba``: the same catch signals and actions, step for step, as plain Python."""
    pytest.importorskip("numba")
    path = tmp_path / "breakout-v5-numba.yaml"
    path.write_text(compiled_form(two_step.read_text(encoding="utf-8")), encoding="utf-8")
    specs = [load_checked_spec(two_step), check_spec(load_spec(path), load_plugins())]
    assert specs[1].lookahead[0].params.kernel == "numba"
    assert play_alike(specs, STEPS) > 40


def play_alike(specs, steps: int) -> int:
    """Play two specs side by side from seed 9 and check every step that they give the same
    catch signals and actions; return the steps on which the catch was active."""
    agents = [Agent(spec) for spec in specs]
    envs = [make_env(spec.spec.env) for spec in specs]
    frames = [env.reset(seed=9)[0] for env in envs]
    for agent, frame in zip(agents, frames):
        agent.reset(frame, 9)
    names, active = list(OLD_NAMES), 0
    try:
        for _ in range(steps):
            actions = [agent.act(frame) for agent, frame in zip(agents, frames)]
            first, second = ([agent.signals[n] for n in names] for agent in agents)
            assert first == second and actions[0] == actions[1]
            active += first[0] == 1.0
            frames, ended = step_all(envs, actions)
            if ended:
                break
    finally:
        for env in envs:
            env.close()
    return active


def test_the_shipped_four_step_catch_scores_as_the_python_kernel(tmp_path):
    """breakout-v5.yaml as shipped (four steps; ``kernel: numba``, its every plan of a step in
    one call of the kernel) and with ``kernel: python``: the same catch signals and actions."""
    pytest.importorskip("numba")
    text = SHIPPED.read_text(encoding="utf-8")
    start = text.index("    params: {kernel: numba}")
    path = tmp_path / "breakout-v5-python.yaml"
    path.write_text(text[:start] + "    params: {kernel: python}\n"
                    + text[text.index("\n", start) + 1:], encoding="utf-8")
    specs = [load_checked_spec(SHIPPED), check_spec(load_spec(path), load_plugins())]
    assert [spec.lookahead[0].spec.horizon for spec in specs] == [4, 4]
    assert [spec.lookahead[0].params.kernel for spec in specs] == ["numba", "python"]
    assert play_alike(specs, 400) > 40


def test_without_numba_the_compiled_kernel_is_one_line_saying_what_to_install(monkeypatch):
    from pct_breakout.contact import PaddleResponseParams, make_forward_model

    import pct_perception
    from pct_core.api import EnvInfo

    monkeypatch.setitem(sys.modules, "numba", None)  # import numba: ImportError
    monkeypatch.delitem(sys.modules, "pct_perception._paddle_kernel", raising=False)
    monkeypatch.delattr(pct_perception, "_paddle_kernel", raising=False)
    env = EnvInfo("ALE/Breakout-v5", (210, 160), "grayscale", 4, ("NOOP", "FIRE", "RIGHT",
                                                                  "LEFT"), 0.25)
    with pytest.raises(ImportError) as caught:
        make_forward_model(PaddleResponseParams(kernel="numba"), env)
    assert str(caught.value) == ("the compiled paddle_response kernel needs numba: pip install "
                                 "'pctagent[fast]' (or kernel: python)")
    assert make_forward_model(PaddleResponseParams(), env).response.sticky == 0.25
