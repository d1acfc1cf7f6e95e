"""Wiring, step order, input functions and the actuator of a compiled hierarchy."""

import pytest
from core.fixtures import checked, hierarchy

ACTIONS = {"NOOP": 0, "FIRE": 1, "RIGHT": 2, "LEFT": 3}  # BreakoutNoFrameskip-v4

THREE_LEVELS_WRITTEN_BOTTOM_UP = """
units:
  bottom:
    perception: b
    reference: {unit: middle}
  middle:
    perception: {signals: {a: 1.0, b: -1.0}}
    reference: {unit: top}
    gain: 2.0
  top:
    perception: a
    reference: 10
    gain: 0.5
actuator: {input: bottom, positive: RIGHT, negative: LEFT, launch: {enabled: false}}
"""


def test_levels_and_step_order_follow_the_wiring_not_the_file_order(tmp_path):
    spec = checked(tmp_path, THREE_LEVELS_WRITTEN_BOTTOM_UP)
    assert spec.levels == {"top": 1, "middle": 2, "bottom": 3}
    assert spec.order == ("top", "middle", "bottom")


def test_output_of_the_unit_above_is_the_reference_below_in_the_same_step(tmp_path):
    h = hierarchy(tmp_path, THREE_LEVELS_WRITTEN_BOTTOM_UP)
    action = h.step({"a": 4.0, "b": 1.0})
    top, middle, bottom = h.units["top"], h.units["middle"], h.units["bottom"]
    assert (top.reference, top.perception, top.error, top.output) == (10.0, 4.0, 6.0, 3.0)
    assert (middle.reference, middle.perception, middle.output) == (3.0, 3.0, 0.0)
    assert (bottom.reference, bottom.perception, bottom.output) == (0.0, 1.0, -1.0)
    assert action == ACTIONS["LEFT"]


def test_input_functions_weighted_sum_bias_abs_sign(tmp_path):
    h = hierarchy(tmp_path, """
units:
  plain: {perception: {signals: {a: 2.0, b: 3.0}, bias: 1.0}}
  absolute: {perception: {signals: {a: 1.0, b: -1.0}, transform: abs}}
  signed: {perception: {signals: {a: 1.0, b: -1.0}, transform: sign}}
  scaled: {perception: {signals: {b: -4.0}}}
actuator: {positive: RIGHT, negative: LEFT, launch: {enabled: false}}
""")
    h.step({"a": 1.0, "b": 5.0})
    u = h.units
    assert u["plain"].perception == 2.0 + 15.0 + 1.0
    assert u["absolute"].perception == 4.0
    assert u["signed"].perception == -1.0
    assert u["scaled"].perception == -20.0


def test_reference_from_a_signal_with_scale_and_offset(tmp_path):
    h = hierarchy(tmp_path, """
units:
  u: {perception: a, reference: {signal: b, scale: 2.0, offset: -1.0}}
actuator: {positive: RIGHT, negative: LEFT, launch: {enabled: false}}
""")
    h.step({"a": 0.0, "b": 3.0})
    assert h.units["u"].reference == 5.0


def test_reset_between_episodes_clears_integrators_and_press_state(tmp_path):
    h = hierarchy(tmp_path, """
units:
  u: {perception: a, reference: 1, output: {function: integrator}}
actuator: {positive: RIGHT, negative: LEFT, launch: {enabled: false}}
""")
    for _ in range(3):
        h.step({"a": 0.0, "b": 0.0})
    assert h.units["u"].output == 3.0 and h.actuator.press_rate > 0
    h.reset()
    assert h.units["u"].output == 0.0 and h.actuator.press_rate == 0.0
    h.step({"a": 0.0, "b": 0.0})
    assert h.units["u"].output == 1.0


ACTUATOR_ONLY = """
units:
  u: {{perception: a, reference: 0, gain: -1}}
actuator: {{positive: RIGHT, negative: LEFT, dead_band: 0.5, press_limit: {limit},
            press_rate_slow: 2, launch: {{every: 2}}}}
"""


def actions(h, drives, go=0.0):
    return [h.step({"a": d, "b": 0.0, "go": go}) for d in drives]


def test_dead_band_and_direction_by_action_meaning(tmp_path):
    h = hierarchy(tmp_path, ACTUATOR_ONLY.format(limit=0))
    got = actions(h, [2.0, 0.5, -0.5, -2.0, 0.0])
    assert got == [ACTIONS[a] for a in ("RIGHT", "NOOP", "NOOP", "LEFT", "NOOP")]


def test_press_integrator_releases_when_the_limit_is_reached(tmp_path):
    h = hierarchy(tmp_path, ACTUATOR_ONLY.format(limit=3))
    got = actions(h, [5.0] * 7)
    assert got == [ACTIONS[a] for a in ("RIGHT", "RIGHT", "NOOP") * 2 + ("RIGHT",)]


def test_press_limit_two_halves_the_press_rate(tmp_path):
    h = hierarchy(tmp_path, ACTUATOR_ONLY.format(limit=2))
    got = actions(h, [-5.0] * 6)
    assert got == [ACTIONS["LEFT"], ACTIONS["NOOP"]] * 3


def test_changing_direction_restarts_the_press_count(tmp_path):
    h = hierarchy(tmp_path, ACTUATOR_ONLY.format(limit=3))
    got = actions(h, [5.0, 5.0, -5.0, -5.0, -5.0])
    assert got == [ACTIONS[a] for a in ("RIGHT", "RIGHT", "LEFT", "LEFT", "NOOP")]


def test_press_rate_is_the_leaky_average_of_signed_presses(tmp_path):
    h = hierarchy(tmp_path, ACTUATOR_ONLY.format(limit=0))
    rate = 0.0
    for drive, pressed in ((5.0, 1), (5.0, 1), (0.0, 0), (-5.0, -1)):
        h.step({"a": drive, "b": 0.0, "go": 0.0})
        rate += (pressed - rate) / 2.0
        assert h.actuator.press_rate == pytest.approx(rate)


def test_launch_presses_fire_every_other_step_while_the_signal_is_on(tmp_path):
    h = hierarchy(tmp_path, ACTUATOR_ONLY.format(limit=0))
    got = actions(h, [5.0] * 4, go=1.0)
    assert got == [ACTIONS["FIRE"], ACTIONS["NOOP"]] * 2
    assert actions(h, [5.0], go=0.0) == [ACTIONS["RIGHT"]]


def test_press_rate_is_offered_to_units_as_a_signal(tmp_path):
    h = hierarchy(tmp_path, """
units:
  rate: {perception: press_rate, reference: 1}
actuator: {positive: RIGHT, negative: LEFT, press_rate_slow: 1, launch: {enabled: false}}
""")
    h.step({"a": 0.0, "b": 0.0})
    assert h.units["rate"].perception == 0.0
    h.step({"a": 0.0, "b": 0.0})
    assert h.units["rate"].perception == 1.0  # it pressed RIGHT on the first step


def test_episode_step_counts_the_steps_since_reset_in_both_step_paths(tmp_path):
    one_pass = """
units:
  clock: {perception: episode_step, reference: 0}
actuator: {positive: RIGHT, negative: LEFT, launch: {enabled: false}}
"""
    two_passes = """
units:
  clock: {perception: episode_step, reference: 0}
  above: {perception: {units: {clock: 1.0}}, reference: 0}
actuator: {input: clock, positive: RIGHT, negative: LEFT, launch: {enabled: false}}
"""
    for text in (one_pass, two_passes):
        h = hierarchy(tmp_path, text)
        seen = []
        for _ in range(3):
            h.step({"a": 0.0, "b": 0.0})
            seen.append(h.units["clock"].perception)
        assert seen == [0.0, 1.0, 2.0]
        h.reset()
        h.step({"a": 0.0, "b": 0.0})
        assert h.units["clock"].perception == 0.0


def test_episode_frame_counts_emulator_frames_in_every_step_path(tmp_path):
    """``episode_frame`` is ``episode_step`` times the env's frameskip (1 here, 4 in ALE v5),
    in the fused one-pass step, the two-pass step and the positional step."""
    from dataclasses import replace

    from pct_core.control.hierarchy import Hierarchy
    body = """
units:
  clock: {perception: episode_frame, reference: 0}
  above: {perception: {units: {clock: 1.0}}, reference: 0}
actuator: {input: clock, positive: RIGHT, negative: LEFT, launch: {enabled: false}}
"""
    one_pass = """
units:
  clock: {perception: episode_frame, reference: 0}
actuator: {positive: RIGHT, negative: LEFT, launch: {enabled: false}}
"""
    for text in (one_pass, body):
        spec = checked(tmp_path, text)
        for frameskip in (1, 4):
            four = replace(spec, env_info=replace(spec.env_info, frameskip=frameskip))
            for order in (None, ("a", "b", "go")):
                h = Hierarchy(four, order)
                h.reset()
                seen = []
                for _ in range(3):
                    if order is None:
                        h.step({"a": 0.0, "b": 0.0})
                    else:
                        h.step_values([0.0, 0.0, 0.0])
                    seen.append(h.units["clock"].perception)
                assert seen == [0.0, frameskip, 2.0 * frameskip]
                h.reset()
                h.step({"a": 0.0, "b": 0.0, "go": 0.0})
                assert h.units["clock"].perception == 0.0
