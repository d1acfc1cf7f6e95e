"""Look-ahead (issue 27): forward models from plugins, the core's search, a YAML ``choose``.

* The search maths: a candidate's score is the best over every plan that begins with its
  press (checked against plain enumeration, Hypothesis drawing the presses, horizon and
  scores).
* A forward model registered through the plugin API (``pct_register_forward_models``, its
  fields and hook name checked as every hook's are) scores candidates on the real emulator's
  frames, through a perceiver that reports a state; its signals reach the hierarchy by name
  and by position, and a ``choose`` switch picks the best.
* What cannot work is refused before the game starts, in one line.
"""

from __future__ import annotations

import importlib.metadata as metadata
import itertools
import math
import sys
import zlib

import pytest
from core.fixtures import SIGNALS, DictPerceiver
from hypothesis import given, settings
from hypothesis import strategies as st
from support import hook_plugin

from pct_core.api import ForwardModelEntry, Lookahead, PerceptionProvider
from pct_core.binding.check import check_spec
from pct_core.binding.envs import make_env
from pct_core.cli import main
from pct_core.control.lookahead import best_scores, follow_ups
from pct_core.errors import PerceptionError, SpecError
from pct_core.play.agent import Agent
from pct_core.plugins.registry import (
    PluginError,
    PluginInfo,
    PluginRegistry,
    forward_models_of,
    load_plugins,
)
from pct_core.spec.load import load_spec

# --- the search maths ---------------------------------------------------------------------

PRESSES = st.lists(st.integers(-3, 3), min_size=1, max_size=3, unique=True)


def table(seed: int):
    """A score that is an arbitrary (hash-drawn) number for each plan."""
    def score(situation, plan):
        return zlib.crc32(repr((seed, situation, plan)).encode()) / 2**32
    return score


@given(PRESSES, st.integers(1, 4))
def test_follow_ups_are_every_sequence_of_the_presses_once(presses, horizon):
    follow = follow_ups(presses, horizon)
    assert len(follow) == len(presses) ** (horizon - 1)
    assert len(set(follow)) == len(follow)
    assert all(len(rest) == horizon - 1 and set(rest) <= set(presses) for rest in follow)


def test_follow_ups_need_a_horizon():
    assert follow_ups([0, 1], 1) == ((),)
    with pytest.raises(ValueError, match="horizon must be at least 1"):
        follow_ups([0, 1], 0)


@settings(max_examples=200)
@given(PRESSES, st.integers(1, 4), st.integers(0, 2**32 - 1))
def test_a_candidates_score_is_the_best_plan_that_begins_with_its_press(presses, horizon, seed):
    score = table(seed)
    got = best_scores(score, "now", presses, follow_ups(presses, horizon))
    every = list(itertools.product(presses, repeat=horizon))
    assert got == [max(score("now", plan) for plan in every if plan[0] == first)
                   for first in presses]
    assert max(got) == max(score("now", plan) for plan in every)


@given(PRESSES, st.integers(1, 3), st.integers(0, 2**32 - 1))
def test_steps_the_score_does_not_read_change_nothing(presses, horizon, seed):
    """A score of the first ``horizon`` presses only: one more step scores the same."""
    inner = table(seed)

    def score(situation, plan):
        return inner(situation, plan[:horizon])
    short = best_scores(score, 0, presses, follow_ups(presses, horizon))
    assert best_scores(score, 0, presses, follow_ups(presses, horizon + 1)) == short


class Reach:
    """A toy forward model: the presses of a plan add up to a position; the closer it ends to
    the target the perceiver reports (``signal a``), the better. No target (0): no situation."""

    def situation(self, state, horizon):
        return None if state == 0.0 else state

    def score(self, situation, plan):
        return -abs(situation - sum(plan))


def test_a_lookahead_gives_one_signal_per_candidate_and_whether_it_was_active():
    look = Lookahead("step", Reach(), (("stay", 0), ("up", 1), ("down", -1)), 2, "target")
    assert look.signal_names == ("step.active", "step.stay", "step.up", "step.down")
    assert look.values(2.0) == [1.0, -1.0, 0.0, -2.0]  # up then up reaches 2
    assert look.values(-1.0) == [1.0, 0.0, -1.0, 0.0]  # stay then down, or down then stay
    assert look.values(0.0) == [0.0, 0.0, 0.0, 0.0]
    given = Lookahead("step", Reach(), (("stay", 0), ("up", 1)), 3, "target",
                      follow_ups([1], 3))
    assert given.values(3.0) == [1.0, -1.0, 0.0]


# --- through the plugin API, on the emulator's frames ----------------------------------------

class TargetPerceiver(DictPerceiver):
    """The test perceiver, which also reports the state ``target`` (its signal ``a``)."""

    def model_state(self, kind):
        assert kind == "target"
        return self.values["a"]


class PositionalTargetPerceiver(TargetPerceiver):
    signal_order = ("go", "b", "a")

    def perceive_values(self, frame):
        return [self.values[name] for name in self.signal_order]


REACH = ForwardModelEntry("reach", "how close a plan's presses end to the target", "target",
                          lambda params, env: Reach())


def registry(factory=TargetPerceiver, states=None) -> PluginRegistry:
    provider = PerceptionProvider(name="toy", signals=SIGNALS, factory=factory,
                                  states={"target": "signal a"} if states is None else states)
    return PluginRegistry(plugins=[PluginInfo("test-plugin", "tests", "0", (provider,), (),
                                              (REACH,))])


SPEC = """\
name: toy
env: {id: BreakoutNoFrameskip-v4}
perception: {plugin: toy}
lookahead:
  step: {model: reach, candidates: {stay: 0, up: 1, down: -1}, horizon: 2}
units:
  pick:
    switch:
      function: choose
      scores: [-9, {signal: step.stay}, {signal: step.up}, {signal: step.down}]
      enable: {signal: step.active}
  press:
    switch: {function: selector, by: {unit: pick}, inputs: [0, 0, 1, -1]}
actuator: {positive: RIGHT, negative: LEFT, dead_band: 0.5, launch: {enabled: false}}
"""


def checked(tmp_path, factory=TargetPerceiver, text=SPEC, states=None):
    path = tmp_path / "toy.yaml"
    path.write_text(text, encoding="utf-8")
    return check_spec(load_spec(path), registry(factory, states))


@pytest.mark.parametrize("factory", [TargetPerceiver, PositionalTargetPerceiver])
def test_the_core_scores_the_candidates_and_choose_picks_the_best(tmp_path, factory):
    spec = checked(tmp_path, factory)
    assert list(spec.lookahead_signals) == ["step.active", "step.stay", "step.up", "step.down"]
    env = make_env(spec.spec.env)
    meanings = env.unwrapped.get_action_meanings()
    agent = Agent(spec)
    frame, _ = env.reset(seed=1)
    agent.reset(frame, 1)
    if factory is PositionalTargetPerceiver:
        assert agent.hierarchy.signal_layout[:7] == ("go", "b", "a", "step.active", "step.stay",
                                                     "step.up", "step.down")
    for target, pick, scores, meaning in [(2.0, 2, [-1.0, 0.0, -2.0], "RIGHT"),
                                          (-2.0, 3, [-1.0, -2.0, 0.0], "LEFT"),
                                          (0.0, 0, [0.0, 0.0, 0.0], "NOOP"),
                                          (0.4, 1, [-0.4, -0.4, -0.4], "NOOP")]:
        agent.perceiver.values["a"] = target
        action = agent.act(frame)
        signals = agent.signals
        assert [signals[f"step.{c}"] for c in ("stay", "up", "down")] == pytest.approx(scores)
        assert signals["step.active"] == (target != 0.0)
        assert agent.hierarchy.units["pick"].output == pick
        assert meanings[action] == meaning
        frame, *_ = env.step(action)
    env.close()


def test_a_perceiver_that_does_not_report_its_providers_state_is_stopped(tmp_path):
    with pytest.raises(PerceptionError, match="perception 'toy' declares states but its "
                                              "perceiver has no model_state"):
        Agent(checked(tmp_path, DictPerceiver))


def test_a_model_that_reads_a_state_the_perception_does_not_report_is_refused(tmp_path):
    with pytest.raises(SpecError) as caught:
        checked(tmp_path, states={})
    assert "toy.yaml:5: lookahead.step.model: forward model 'reach' reads state 'target', " \
           "which perception 'toy' does not report" in str(caught.value)


def test_a_lookahead_signal_that_another_signal_has_is_refused(tmp_path):
    text = SPEC.replace("step: {model", "a: {model").replace("{signal: step.", "{signal: a.")
    spec = checked(tmp_path, text=text)  # 'a.stay' is not 'a'
    assert "a.stay" in spec.lookahead_signals
    provider_signals = {**SIGNALS, "step.up": "a perception signal with a dot"}
    provider = PerceptionProvider(name="toy", signals=provider_signals, factory=TargetPerceiver,
                                  states={"target": "signal a"})
    reg = PluginRegistry(plugins=[PluginInfo("t", "tests", "0", (provider,), (), (REACH,))])
    path = tmp_path / "toy.yaml"
    path.write_text(SPEC, encoding="utf-8")
    with pytest.raises(SpecError, match="lookahead.step: look-ahead 'step' gives signal "
                                        "'step.up', which another signal already has"):
        check_spec(load_spec(path), reg)


PONG = """\
name: pong-look
env: {id: PongNoFrameskip-v4}
perception: {plugin: pong}
lookahead:
  catch: {model: paddle_response, candidates: {rest: 0, up: 1}}  # <-
units:
  press: {perception: press_rate}
actuator: {positive: RIGHT, negative: LEFT}
"""


def test_the_shipped_model_on_a_perception_without_its_state_is_one_line(write_yaml, capsys):
    path = write_yaml(PONG)
    assert main(["validate", str(path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert f"{path}:5: lookahead.catch.model: forward model 'paddle_response' reads state " \
           "'paddle_ball', which perception 'pong' does not report (allowed: opponent_margin, " \
           "paddle_window)" \
           in err


# --- the hook -----------------------------------------------------------------------------

def test_a_plugin_registers_forward_models_through_the_hook():
    assert forward_models_of(hook_plugin("pct_register_forward_models", REACH), "theirs") == (REACH,)
    shipped = load_plugins().forward_models
    assert shipped["paddle_response"].state == "paddle_ball"


@pytest.mark.parametrize("field, value, message", [
    ("name", "", "a forward model's name must be a non-empty string"),
    ("factory", "make", "forward model 'reach': factory must be callable"),
    ("state", 3, "forward model 'reach': state must be a state kind"),
    ("params_model", dict, "params_model must be None or a pydantic model class"),
])
def test_a_forward_model_with_a_field_of_the_wrong_type_is_refused(field, value, message):
    entry = ForwardModelEntry(**{**REACH.__dict__, field: value})
    with pytest.raises(PluginError) as caught:
        forward_models_of(hook_plugin("pct_register_forward_models", entry), "theirs")
    assert "\n" not in str(caught.value) and message in str(caught.value)


def test_a_misspelled_hook_is_caught():
    with pytest.raises(PluginError, match="pct_register_forward_model"):
        forward_models_of(hook_plugin("pct_register_forward_model", REACH), "theirs")


def test_a_third_party_cannot_take_a_built_in_models_name(tmp_path, monkeypatch):
    (tmp_path / "theirs_models.py").write_text(
        "from pct_core.api import ForwardModelEntry, hookimpl\n\n"
        "@hookimpl\n"
        "def pct_register_forward_models(register):\n"
        "    register(ForwardModelEntry('paddle_response', 'theirs', 'x', lambda p, e: None))\n",
        encoding="utf-8")
    monkeypatch.syspath_prepend(str(tmp_path))
    sys.modules.pop("theirs_models", None)
    theirs = metadata.EntryPoint("theirs", "theirs_models", "pctagent")
    loaded = load_plugins([*metadata.entry_points(group="pctagent"), theirs])
    assert [f.reason for f in loaded.failures if f.name == "theirs"] == [
        "forward model 'paddle_response' is already registered by another plugin; this plugin "
        "is left out"]
    assert loaded.forward_models["paddle_response"].summary != "theirs"


def test_a_forward_model_that_cannot_be_built_is_one_line(tmp_path):
    def broken(params, env):
        raise RuntimeError("no model today")

    spec = checked(tmp_path)
    item = spec.lookahead[0]
    spec = spec.__class__(**{**spec.__dict__, "lookahead": (
        item.__class__(item.name, item.spec, ForwardModelEntry("reach", "", "target", broken),
                       item.params),)})
    with pytest.raises(PerceptionError) as caught:
        Agent(spec)
    assert str(caught.value) == ("forward model 'reach' of look-ahead 'step' could not be "
                                 "built: RuntimeError: no model today")


@pytest.mark.parametrize("bad", [math.nan, math.inf, "high"])
def test_a_score_that_is_not_a_finite_number_stops_the_episode_naming_the_signal(tmp_path, bad):
    class Broken(Reach):
        def score(self, situation, plan):
            return bad if plan[0] == 1 else 0.0

    spec = checked(tmp_path)
    item = spec.lookahead[0]
    entry = ForwardModelEntry("reach", "", "target", lambda params, env: Broken())
    spec = spec.__class__(**{**spec.__dict__, "lookahead": (
        item.__class__(item.name, item.spec, entry, item.params),)})
    env = make_env(spec.spec.env)
    frame, _ = env.reset(seed=1)
    env.close()
    agent = Agent(spec)
    agent.reset(frame, 1)
    agent.act(frame)  # no target: nothing scored
    agent.perceiver.values["a"] = 2.0
    with pytest.raises(PerceptionError) as caught:
        agent.act(frame)
    assert str(caught.value) == (f"look-ahead 'step' (forward model 'reach') gave {bad!r} for "
                                 "signal 'step.up' (scores must be finite numbers)")


@given(PRESSES, st.integers(1, 4), st.integers(0, 2**32 - 1))
def test_a_lookahead_scores_as_best_scores(presses, horizon, seed):
    class Table:
        def situation(self, state, horizon):
            return state

        score = staticmethod(table(seed))

    look = Lookahead("t", Table(), tuple((f"c{i}", p) for i, p in enumerate(presses)), horizon,
                     "s")
    assert look.values("now") == [1.0, *best_scores(table(seed), "now", presses,
                                                    follow_ups(presses, horizon))]


@given(PRESSES, st.integers(1, 4), st.integers(0, 2**32 - 1))
def test_a_model_that_scores_plans_in_one_call_gives_the_same_values(presses, horizon, seed):
    score = table(seed)

    class One:
        def situation(self, state, horizon):
            return state

        def score(self, situation, plan):
            return score(situation, plan)

    class Batch(One):
        calls = 0

        def score_plans(self, situation, plans):
            Batch.calls += 1
            return [score(situation, plan) for plan in plans]

    candidates = tuple((f"c{i}", p) for i, p in enumerate(presses))
    one, batch = (Lookahead("t", model, candidates, horizon, "s") for model in (One(), Batch()))
    assert batch.values("now") == one.values("now")
    assert Batch.calls == 1
