"""An actuator with several axes: per-axis dead band and integrator, combined by action meaning."""

from __future__ import annotations

import pytest
from core.fixtures import registry
from support import pct_inprocess

from pct_core.binding.check import check_spec
from pct_core.cli import main
from pct_core.control.actuator import combined_name, missing_combinations, parts_of
from pct_core.control.hierarchy import Hierarchy
from pct_core.errors import SpecError
from pct_core.spec.load import load_spec
from pct_core.spec.model import AxisSpec

SPACE_INVADERS = ("NOOP", "FIRE", "RIGHT", "LEFT", "RIGHTFIRE", "LEFTFIRE")  # its minimal set

# Units h and v output their signal unchanged (error = 0 - a, gain -1), so a test sets the drives.
TWO_AXES = """\
name: axes
env: {{id: {env}{kwargs}}}
perception: {{plugin: dict}}
units:
  h: {{perception: a, reference: 0, gain: -1}}
  v: {{perception: b, reference: 0, gain: -1}}
actuator:
  axes:
    horizontal: {{input: h, positive: RIGHT, negative: LEFT, dead_band: 0.5{h_extra}}}
    {second}
  launch: {{enabled: {launch}}}
"""
FIRE_AXIS = "fire: {input: v, positive: FIRE, dead_band: 0.5, press_limit: 2}"
VERTICAL_AXIS = "vertical: {input: v, positive: UP, negative: DOWN, dead_band: 0.5}"


def build(tmp_path, env="ALE/SpaceInvaders-v5", kwargs="", second=FIRE_AXIS, h_extra="",
          launch="false") -> Hierarchy:
    path = tmp_path / "axes.yaml"
    path.write_text(TWO_AXES.format(env=env, kwargs=kwargs, second=second, h_extra=h_extra,
                                    launch=launch))
    return Hierarchy(check_spec(load_spec(path), registry()))


@pytest.fixture
def hier(tmp_path):
    """``hier(**build_kwargs)`` -> (hierarchy, the action meanings of its environment)."""
    def make(**kwargs):
        h = build(tmp_path, **kwargs)
        checked = check_spec(load_spec(tmp_path / "axes.yaml"), registry())
        return h, list(checked.env_info.action_meanings)
    return make


def play(h: Hierarchy, meanings, drives, go=0.0) -> list[str]:
    return [meanings[h.step({"a": a, "b": b, "go": go})] for a, b in drives]


# ----------------------------------------------------------- meanings as sets of buttons

def test_meanings_are_sets_of_buttons_in_the_ale_order():
    assert parts_of("NOOP") == frozenset()
    assert parts_of("UPRIGHTFIRE") == {"UP", "RIGHT", "FIRE"}
    assert parts_of("DOWNLEFT") == {"DOWN", "LEFT"}
    assert parts_of("RIGHTUP") is None and parts_of("UPDOWN") is None and parts_of("JUMP") is None
    assert combined_name(frozenset({"FIRE", "LEFT", "DOWN"})) == "DOWNLEFTFIRE"
    assert combined_name(frozenset()) == "NOOP"
    assert combined_name(frozenset({"RIGHT", "LEFT"})) == "RIGHT+LEFT"  # no such action


def test_missing_combinations_name_what_the_game_lacks():
    axes = {"horizontal": AxisSpec(input="h", positive="RIGHT", negative="LEFT"),
            "fire": AxisSpec(input="f", positive="FIRE")}
    assert missing_combinations(axes, SPACE_INVADERS) == []
    assert missing_combinations(axes, ("NOOP", "FIRE", "RIGHT", "LEFT")) == ["RIGHTFIRE",
                                                                            "LEFTFIRE"]


# ----------------------------------------------------------- combining, stepping

def test_horizontal_and_fire_combine_on_a_minimal_action_set(hier):
    h, meanings = hier()
    got = play(h, meanings, [(2, 2), (-2, 0), (0, 2), (0, -2), (0.4, 0.4), (-2, 2)])
    # fire is one-way: a negative drive (or one inside the dead band) presses nothing
    assert got == ["RIGHTFIRE", "LEFT", "FIRE", "NOOP", "NOOP", "LEFTFIRE"]


def test_fire_press_limit_alternates_press_and_release_while_moving(hier):
    h, meanings = hier()
    assert play(h, meanings, [(2, 2)] * 4) == ["RIGHTFIRE", "RIGHT"] * 2


def test_three_axes_on_the_full_action_set(hier):
    h, meanings = hier(env="BreakoutNoFrameskip-v4", kwargs=", kwargs: {full_action_space: true}",
                       second=VERTICAL_AXIS + "\n    " + FIRE_AXIS.replace("input: v", "input: h"))
    assert [a.name for a in h.actuator.axes] == ["horizontal", "vertical", "fire"]
    got = play(h, meanings, [(2, 2), (-2, -2), (0, 2), (0, 0), (-2, 2)])
    assert got == ["UPRIGHTFIRE", "DOWNLEFT", "UP", "NOOP", "UPLEFT"]


def test_each_axis_has_its_own_press_rate_signal_and_press_rate_is_the_first(tmp_path):
    h = build(tmp_path, h_extra=", press_rate_slow: 2", second=FIRE_AXIS.replace(
        "press_limit: 2", "press_rate_slow: 1"))
    signals = {"a": 2.0, "b": 2.0, "go": 0.0}
    h.step(signals)
    h.step(signals)
    assert signals["press_rate_horizontal"] == 0.5 and signals["press_rate_fire"] == 1.0
    assert signals["press_rate"] == signals["press_rate_horizontal"]
    assert h.actuator.press_rate == 0.75 and h.actuator.axes[1].press_rate == 1.0


def test_a_unit_can_perceive_an_axis_press_rate(tmp_path):
    path = tmp_path / "rate.yaml"
    path.write_text(spec_text().replace("v: {perception: b,", "v: {perception: press_rate_fire,"))
    h = Hierarchy(check_spec(load_spec(path), registry()))
    h.step({"a": 0.0, "b": 0.0, "go": 0.0})
    assert h.units["v"].perception == 0.0 and h.units["v"].output == 0.0


def test_launch_overrides_every_axis_and_holds_their_integrators(hier):
    h, meanings = hier(launch="true")
    assert play(h, meanings, [(2, 2)] * 3, go=1.0) == ["FIRE", "NOOP", "FIRE"]
    assert all(axis.pressed == 0 and axis.count == 0 for axis in h.actuator.axes)
    assert play(h, meanings, [(2, 2)]) == ["RIGHTFIRE"]


def test_launch_between_is_pressed_on_the_other_steps_instead_of_noop(hier):
    """A plunger pulled by one action and released by another (Video Pinball: DOWN, FIRE)."""
    h, meanings = hier(launch="true, action: RIGHT, between: LEFTFIRE")
    assert play(h, meanings, [(0, 0)] * 4, go=1.0) == ["RIGHT", "LEFTFIRE"] * 2
    assert play(h, meanings, [(-2, 0)]) == ["LEFT"]  # no launch: the axes again


def test_a_launch_between_that_is_no_action_of_the_game_is_one_line(tmp_path):
    found = problems(tmp_path, spec_text(launch="true, between: UPRIGHT"))
    assert len(found) == 1 and "actuator.launch.between" in found[0] \
        and "'UPRIGHT' is not one of" in found[0] and "LEFTFIRE" in found[0]


def test_reset_clears_every_axis(hier):
    h, meanings = hier()
    play(h, meanings, [(2, 2)] * 3)
    h.reset()
    assert all(axis.press_rate == 0.0 and axis.count == 0 for axis in h.actuator.axes)


# ----------------------------------------------------------- errors: one line, file:line

def problems(tmp_path, text: str) -> list[str]:
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    with pytest.raises(SpecError) as info:
        check_spec(load_spec(path), registry())
    return [str(p) for p in info.value.problems]


def spec_text(**kwargs) -> str:
    values = dict(env="ALE/SpaceInvaders-v5", kwargs="", second=FIRE_AXIS, h_extra="",
                  launch="false")
    values.update(kwargs)
    return TWO_AXES.format(**values)


def test_a_combination_the_game_lacks_is_one_line_naming_what_it_offers(tmp_path):
    (line,) = problems(tmp_path, spec_text(env="BreakoutNoFrameskip-v4"))
    assert line.endswith("bad.yaml:8: actuator.axes: the axes combine into RIGHTFIRE, LEFTFIRE, "
                         "not ones of BreakoutNoFrameskip-v4's actions (try env.kwargs."
                         "full_action_space: true, or fewer axes) (allowed: NOOP, FIRE, "
                         "RIGHT, LEFT)")


def test_two_axes_on_the_same_buttons_cannot_combine(tmp_path):
    (line,) = problems(tmp_path, spec_text(second="other: {input: v, positive: LEFT}"))
    assert "bad.yaml:8: actuator.axes: the axes combine into RIGHT+LEFT" in line


def test_an_axis_action_must_be_buttons(tmp_path):
    (line,) = problems(tmp_path, spec_text(second="fire: {input: v, positive: NOOP}"))
    assert "bad.yaml:10: actuator.axes.fire.positive: 'NOOP' is not a button" in line


def test_an_axis_input_must_be_a_unit(tmp_path):
    (line,) = problems(tmp_path, spec_text(second="fire: {input: w, positive: FIRE}"))
    assert "bad.yaml:10: actuator.axes.fire.input: unknown unit 'w' (allowed: h, v)" in line


ERROR_CASES = {
    "one-axis keys beside axes": (
        lambda t: t.replace("actuator:\n", "actuator:\n  dead_band: 0.2\n"),
        "actuator: with axes, write dead_band inside each axis, not beside axes"),
    "press limit 1 in an axis": (
        lambda t: t.replace("press_limit: 2", "press_limit: 1"),
        "actuator.axes.fire: press_limit 1 would never press"),
    "unknown key in an axis": (
        lambda t: t.replace("press_limit: 2", "press_limt: 2"),
        "actuator.axes.fire.press_limt: unknown key (allowed: input, positive, negative, "
        "dead_band, dead_band_signals, dead_band_units, press_limit, press_rate_slow)"),
    "axis without input": (
        lambda t: t.replace("{input: v, positive: FIRE", "{positive: FIRE"),
        "actuator.axes.fire.input: missing required key"),
}


@pytest.mark.parametrize("name", list(ERROR_CASES))
def test_axes_structure_errors_are_one_line_with_exit_code_2(name, write_yaml, capsys):
    edit, message = ERROR_CASES[name]
    path = write_yaml(edit(spec_text()))
    assert main(["validate", str(path)]) == 2
    lines = capsys.readouterr().err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(f"{path}:") and message in lines[0], lines


def test_validate_exits_2_on_a_missing_combination(write_yaml):
    text = (spec_text(env="BreakoutNoFrameskip-v4").replace("plugin: dict", "plugin: breakout")
            .replace("perception: a,", "perception: paddle_x,")
            .replace("perception: b,", "perception: landing_x,"))
    result = pct_inprocess("validate", str(write_yaml(text)))
    assert result.returncode == 2
    (line,) = result.stderr.strip().splitlines()
    assert ":8: actuator.axes: the axes combine into RIGHTFIRE, LEFTFIRE" in line
    assert "Traceback" not in result.stderr


def test_the_one_axis_form_is_unchanged(tmp_path):
    path = tmp_path / "one.yaml"
    path.write_text("name: t\nenv: {id: BreakoutNoFrameskip-v4}\nperception: {plugin: dict}\n"
                    "units:\n  u: {perception: a, reference: 0, gain: -1}\n"
                    "actuator: {positive: RIGHT, negative: LEFT, neutral: FIRE, "
                    "launch: {enabled: false}}\n")
    h = Hierarchy(check_spec(load_spec(path), registry()))
    assert [h.step({"a": d, "b": 0.0, "go": 0.0}) for d in (1.0, 0.0, -1.0)] == [2, 1, 3]
    assert [a.name for a in h.actuator.axes] == ["press"]
    signals = {"a": 0.0, "b": 0.0, "go": 0.0}
    h.step(signals)
    assert [name for name in signals if name.startswith("press_rate")] == ["press_rate"]


def one_axis_actions(tmp_path, units: str, actuator: str, steps) -> list[str]:
    """The actions a one-axis ``dict`` spec with these units and actuator keys takes, a step
    for each ``(a, b)`` of ``steps``."""
    path = tmp_path / "band.yaml"
    path.write_text("name: t\nenv: {id: BreakoutNoFrameskip-v4}\nperception: {plugin: dict}\n"
                    f"units:\n{units}"
                    "actuator: {positive: RIGHT, negative: LEFT, neutral: NOOP, "
                    f"{actuator}, launch: {{enabled: false}}}}\n")
    checked = check_spec(load_spec(path), registry())
    h = Hierarchy(checked)
    meanings = list(checked.env_info.action_meanings)
    return [meanings[h.step({"a": a, "b": b, "go": 0.0})] for a, b in steps]


def test_the_dead_band_moves_with_its_signals_and_stops_at_zero(tmp_path):
    """dead_band 0.35 + 0.025 * b: 0.75 at b = 16, 0.65 at b = 12; a negative sum is 0."""
    got = one_axis_actions(tmp_path, "  u: {perception: a, reference: 0, gain: -1}\n",
                           "dead_band: 0.35, dead_band_signals: {b: 0.025}",
                           ((0.7, 16), (0.7, 12), (-0.7, 16), (-0.7, 12), (0.01, -100), (0, -100)))
    assert got == ["NOOP", "RIGHT", "NOOP", "LEFT", "RIGHT", "NOOP"]


def test_the_dead_band_moves_with_its_units_outputs(tmp_path):
    """dead_band 0.5 + 1.0 * the unit w's output this step (w = signal b): a band unit above."""
    got = one_axis_actions(tmp_path, "  w: {perception: b, reference: 0, gain: -1}\n"
                           "  u: {perception: a, reference: 0, gain: -1}\n",
                           "input: u, dead_band: 0.5, dead_band_units: {w: 1.0}",
                           ((0.7, 0.0), (0.7, 0.5), (-0.7, 0.5), (-1.2, 0.5), (0.1, -1.0)))
    assert got == ["RIGHT", "NOOP", "NOOP", "LEFT", "RIGHT"]  # a negative band is 0


def test_an_axis_dead_band_moves_with_its_units(hier):
    h, meanings = hier(h_extra=", dead_band_units: {v: 1.0}")  # band 0.5 + v's output, b
    assert play(h, meanings, [(1.0, 0.0)]) == ["RIGHT"]
    assert play(h, meanings, [(1.0, 0.5), (1.6, 0.5)]) == ["NOOP", "RIGHT"]


def test_an_axis_dead_band_moves_with_its_signals(hier):
    h, meanings = hier(h_extra=", dead_band_signals: {go: 1.0}")
    assert play(h, meanings, [(1.0, 0.0)], go=0.0) == ["RIGHT"]
    assert play(h, meanings, [(1.0, 0.0), (1.6, 0.0)], go=1.0) == ["NOOP", "RIGHT"]


@pytest.mark.parametrize(("extra", "message"), [
    ("dead_band_signals: {paddle_wdth: 0.1}",
     "dead_band_signals.paddle_wdth: unknown signal 'paddle_wdth' of perception 'breakout' (allowed:"),
    ("dead_band_units: {vv: 1.0}", "dead_band_units.vv: unknown unit 'vv' (allowed: h, v)"),
])
def test_an_unknown_dead_band_signal_or_unit_is_one_line_naming_the_key(write_yaml, capsys,
                                                                         extra, message):
    text = (spec_text(env="BreakoutNoFrameskip-v4", kwargs=", kwargs: {full_action_space: true}",
                      h_extra=", " + extra)
            .replace("plugin: dict", "plugin: breakout")
            .replace("perception: a,", "perception: paddle_x,")
            .replace("perception: b,", "perception: landing_x,"))
    path = write_yaml(text)
    assert main(["validate", str(path)]) == 2
    (line,) = capsys.readouterr().err.strip().splitlines()
    assert line.startswith(f"{path}:9: actuator.axes.horizontal.{message}"), line


def test_validate_cli_passes_a_good_axes_spec(write_yaml, capsys):
    text = (spec_text(env="BreakoutNoFrameskip-v4", kwargs=", kwargs: {full_action_space: true}")
            .replace("plugin: dict", "plugin: breakout")
            .replace("perception: a,", "perception: paddle_x,")
            .replace("perception: b,", "perception: landing_x,"))
    assert main(["validate", str(write_yaml(text))]) == 0


def test_pong_names_up_and_down_right_and_left_and_meanings_still_combine(hier):
    """Pong's minimal set moves the paddle with RIGHT (up) / LEFT (down): axes use the game's names."""
    h, meanings = hier(env="PongNoFrameskip-v4")
    assert meanings == ["NOOP", "FIRE", "RIGHT", "LEFT", "RIGHTFIRE", "LEFTFIRE"]
    assert play(h, meanings, [(2, 2), (-2, 0), (-2, 2)]) == ["RIGHTFIRE", "LEFT", "LEFTFIRE"]
