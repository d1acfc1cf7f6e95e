"""Signals by position: a perceiver's optional ``signal_order`` and ``perceive_values``.

A hierarchy built with a signal order reads its signals by position; it must
give bit for bit the numbers and actions of the same hierarchy reading a dict
(every shipped hierarchy, several axes, dead-band and launch signals, output
functions that read signals). An agent whose perceiver hands its values back
by position checks them as it checks a dict: NaN, an infinity, a value that is
not a number or a missing value stops the episode with the same one line naming
the signal; ``agent.signals`` is still the dict of every signal, built when asked.
"""

from __future__ import annotations

import math
import struct

import numpy as np
import pytest
from core.fixtures import SIGNALS, DictPerceiver
from support import ROOT

from pct_core.api import PerceptionProvider, PositionalPerceiver
from pct_core.binding.check import check_spec, load_checked_spec
from pct_core.binding.envs import make_env
from pct_core.control.hierarchy import Hierarchy
from pct_core.errors import EpisodeError, PerceptionError
from pct_core.play.agent import Agent
from pct_core.play.runner import run_episode
from pct_core.plugins.registry import PluginInfo, PluginRegistry, load_plugins
from pct_core.spec.load import load_spec
from pct_core.spec.model import EnvSpec

ORDER = ("go", "b", "a")
"""Not the declared order: positions are the perceiver's own."""


class ListPerceiver(DictPerceiver):
    """The in-test ``dict`` perceiver that also hands its values back by position."""

    signal_order = ORDER

    def perceive_values(self, frame):
        return [self.values[name] for name in ORDER]


def provider(factory=ListPerceiver) -> PerceptionProvider:
    return PerceptionProvider(name="list", signals=SIGNALS, factory=factory,
                              launch_action="FIRE", launch_signal="go")


def registry(factory=ListPerceiver) -> PluginRegistry:
    return PluginRegistry(plugins=[PluginInfo("test-plugin", "tests", "0", (provider(factory),))])


BODY = """\
name: test
env: {id: BreakoutNoFrameskip-v4}
perception: {plugin: list}
units:
  follow: {perception: {signals: {a: 1.0}}}
actuator: {positive: RIGHT, negative: LEFT}
"""


def checked(tmp_path, body=BODY, factory=ListPerceiver):
    path = tmp_path / "h.yaml"
    path.write_text(body, encoding="utf-8")
    return check_spec(load_spec(path), registry(factory))


def bits(value: float) -> bytes:
    return struct.pack("<d", value)


def unit_values(h: Hierarchy) -> list[tuple[bytes, ...]]:
    return [tuple(bits(getattr(u, q)) for q in ("reference", "perception", "error", "output"))
            for u in h.units.values()]


def assert_same_steps(checked_spec, names, steps=400, seed=7):
    """A dict hierarchy and a positional one (signal order: ``names`` reversed) on the same
    random signals: the same actions, unit values (bits) and core signals every step."""
    order = tuple(reversed(names))
    by_name, by_position = Hierarchy(checked_spec), Hierarchy(checked_spec, order)
    by_name.reset(5)
    by_position.reset(5)
    rng = np.random.default_rng(seed)
    for _ in range(steps):  # values around the thresholds the units compare with, and some far
        signals = {n: float(rng.choice([rng.uniform(-2, 2), rng.uniform(-200, 200),
                                        rng.integers(0, 3), rng.uniform(1400, 4100)]))
                   for n in names}
        values = [signals[n] for n in order]
        action = by_name.step(signals)
        assert by_position.step_values(values) == action
        assert unit_values(by_position) == unit_values(by_name)
        assert dict(zip(by_position.signal_layout, by_position.signal_values)) == signals
    return by_name, by_position


SHIPPED = ["hierarchies/breakout.yaml", "hierarchies/pong.yaml", "hierarchies/breakout-v5.yaml",
           "hierarchies/pong-v5.yaml", "hierarchies/breakout-paper.yaml",
           "hierarchies/pong-paper.yaml", "hierarchies/kaboom-objects.yaml",
           "hierarchies/lostluggage-objects.yaml", "docs/examples/graph/breakout-graph.yaml"]


@pytest.mark.parametrize("path", SHIPPED)
def test_a_shipped_hierarchy_reads_by_position_as_it_reads_by_name(path):
    checked_spec = load_checked_spec(ROOT / path, load_plugins())
    assert_same_steps(checked_spec, list(checked_spec.signals or checked_spec.provider.signals)
                      + list(checked_spec.lookahead_signals))


AXES = """\
name: axes
env: {id: ALE/SpaceInvaders-v5}
perception: {plugin: list}
units:
  h: {perception: a, reference: {signal: b, scale: 0.5}, gain: -1}
  v: {perception: {signals: {b: 1.0, press_rate_horizontal: 2.0}}, reference: 0, gain: -1,
      output: {function: sign, dead_band: go}}
  w: {perception: {signals: {a: 0.5, b: 0.25, episode_step: 0.001}, bias: 1.0},
      reference: {signal: go}, gain: 1, output: {function: integrator, limit: [-3, 3]}}
actuator:
  axes:
    horizontal: {input: h, positive: RIGHT, negative: LEFT, dead_band: 0.5,
                 dead_band_signals: {go: 0.5}}
    fire: {input: v, positive: FIRE, dead_band: 0.5, press_limit: 2}
  launch: {enabled: false}
"""


def test_several_axes_band_signals_and_functions_reading_signals(tmp_path):
    by_name, by_position = assert_same_steps(checked(tmp_path, AXES), ["a", "b", "go"])
    assert "press_rate_horizontal" in by_position.signal_layout


def test_launch_signal_by_position(tmp_path):
    h = Hierarchy(checked(tmp_path), ORDER)
    h.reset()
    fire = [h.step_values([1.0, 0.0, 0.0]) for _ in range(3)]  # go (first) is on
    assert fire[0] != fire[1] and fire[0] == fire[2]  # FIRE on every other step


def test_step_with_a_dict_on_a_positional_hierarchy(tmp_path):
    """``step(dict)`` still works: the values are put in the layout, the core signals written
    into the dict, as a dict hierarchy does."""
    h = Hierarchy(checked(tmp_path), ORDER)
    h.reset()
    signals = {"a": 3.0, "b": 0.0, "go": 0.0}
    h.step(signals)
    assert signals == {"a": 3.0, "b": 0.0, "go": 0.0, "press_rate": 0.0, "episode_step": 0.0,
                       "episode_frame": 0.0}
    rate = h.actuator.press_rate  # the step's press_rate is the rate before it acts
    h.step(signals)
    assert signals["press_rate"] == rate != 0.0 and signals["episode_step"] == 1.0


# ---------------------------------------------------------------- the agent


@pytest.fixture(scope="module")
def env():
    environment = make_env(EnvSpec(id="BreakoutNoFrameskip-v4"))
    yield environment
    environment.close()


def test_the_agent_steps_by_position_and_builds_signals_when_asked(tmp_path):
    agent = Agent(checked(tmp_path))
    assert isinstance(agent.perceiver, PositionalPerceiver)
    assert agent.hierarchy.signal_layout == (*ORDER, "press_rate", "episode_step",
                                                  "episode_frame")
    frame = np.zeros((210, 160, 3), np.uint8)
    agent.reset(frame)
    assert agent.signals == {}
    agent.perceiver.values.update(a=4.0, b=2.0)
    agent.act(frame)
    assert agent._signals is None  # not built by the step
    assert agent.signals == {"go": 0.0, "b": 2.0, "a": 4.0, "press_rate": 0.0,
                             "episode_step": 0.0, "episode_frame": 0.0}
    assert agent.signals is agent.signals  # built once per step
    assert agent.hierarchy.units["follow"].perception == 4.0


def test_the_same_game_by_position_and_by_name(tmp_path, env):
    class Moving(DictPerceiver):
        def perceive(self, frame):
            self.values["a"] = float(frame[100:190].mean()) - 20.0
            return dict(self.values)

    class MovingList(Moving):
        signal_order = ORDER

        def perceive_values(self, frame):
            return [self.values[name] for name in ORDER] if self.perceive(frame) else []

    rows = []
    for factory in (Moving, MovingList):
        agent = Agent(checked(tmp_path, factory=factory))
        seen: list = []
        result = run_episode(env, agent, 3, max_frames=400, observer=lambda step, frame, action,
                             reward, info, agent: seen.append((action, dict(agent.signals))))
        rows.append((result.score, result.frames, seen))
    assert rows[0] == rows[1] and len(rows[0][2]) == 400


def play_with(env, agent: Agent, values) -> str:
    agent.perceiver.perceive_values = lambda frame: values
    with pytest.raises(EpisodeError) as caught:
        run_episode(env, agent, 0, max_frames=200)
    return str(caught.value)


@pytest.mark.parametrize("value, message", [
    (math.nan, "perception 'list' returned nan for signal 'b' (signals must be finite numbers)"),
    (math.inf, "perception 'list' returned inf for signal 'b'"),
    (-math.inf, "perception 'list' returned -inf for signal 'b'"),
    ("0.5", "perception 'list' returned str '0.5' for signal 'b', not a number"),
    (None, "perception 'list' returned NoneType None for signal 'b', not a number"),
])
def test_a_bad_value_fails_the_episode_naming_its_signal(value, message, env, tmp_path):
    text = play_with(env, Agent(checked(tmp_path)), [0.0, value, 1.0])
    assert text.startswith("episode with seed 0 failed at step 0: PerceptionError: ")
    assert message in text and "\n" not in text


@pytest.mark.parametrize("values, message", [
    ([0.0, 1.0], "perception 'list' did not return its declared signal 'a'"),
    ([], "perception 'list' did not return its declared signal 'go'"),
    ([0.0, 1.0, 2.0, 3.0], "perception 'list' returned 4 values for its 3 signals"),
    ({"a": 1.0, "b": 1.0, "go": 0.0}, "perception 'list' returned dict from perceive_values, "
                                      "not a sequence of signal values"),
    (None, "perception 'list' returned NoneType from perceive_values, not a sequence"),
])
def test_missing_or_extra_values_fail_the_episode(values, message, env, tmp_path):
    text = play_with(env, Agent(checked(tmp_path)), values)
    assert message in text and "\n" not in text


def test_finite_values_play_on(env, tmp_path):
    agent = Agent(checked(tmp_path))
    agent.perceiver.values.update(a=1e308, b=1e308)  # their sum overflows; each is finite
    assert run_episode(env, agent, 0, max_frames=200).frames >= 200
    agent.perceiver.perceive_values = lambda frame: np.array([0.0, 1.0, 2.0])  # any sequence
    assert run_episode(env, agent, 0, max_frames=50).frames >= 50


@pytest.mark.parametrize("order", [("a", "b"), ("a", "b", "go", "a"), ("a", "b", "go", "x"),
                                   None])
def test_a_signal_order_that_is_not_the_declared_signals_is_refused(order, tmp_path):
    class Wrong(ListPerceiver):
        signal_order = order

    with pytest.raises(PerceptionError, match="perception 'list' (gives signal_order|has "
                                              "perceive_values but no usable signal_order)"):
        Agent(checked(tmp_path, factory=Wrong))


def test_a_perceiver_without_perceive_values_is_stepped_by_name(tmp_path):
    agent = Agent(checked(tmp_path, factory=DictPerceiver))
    assert agent.hierarchy.signal_layout is None
    assert not isinstance(agent.perceiver, PositionalPerceiver)
    frame = np.zeros((210, 160, 3), np.uint8)
    agent.reset(frame)
    agent.act(frame)
    assert agent.signals == {"a": 0.0, "b": 0.0, "go": 0.0, "press_rate": 0.0,
                             "episode_step": 0.0, "episode_frame": 0.0}
