"""Every class of spec error gives `file:line: key: message`, exit code 2 and no traceback.

Each case is a whole YAML file; the line that the error must name is marked
with ``# <-`` and the message must contain the expected text.
"""

import pytest
from support import run_pct

from pct_core.cli import main

VALID = """\
name: t
env:
  id: BreakoutNoFrameskip-v4
perception:
  plugin: breakout
units:
  distance:
    perception: {signals: {paddle_x: 1.0, landing_x: -1.0}}
    reference: 0
    gain: -0.5
    output: {function: proportional, limit: [-1, 1]}
  press:
    perception: press_rate
    reference: {unit: distance}
actuator:
  positive: RIGHT
  negative: LEFT
"""


def case(old: str, new: str) -> str:
    assert old in VALID, old
    return VALID.replace(old, new, 1)


LOOKAHEAD = """\
lookahead:
  catch:
    model: paddle_response
    candidates: {rest: 0, right: 1, left: -1}
    horizon: 2
"""


def look(line: str) -> str:
    """VALID with a look-ahead whose line starting like ``line`` is replaced by it."""
    key = line.split(":")[0]
    lines = LOOKAHEAD.splitlines(keepends=True)
    if any(old.startswith(key + ":") for old in lines):
        lines = [line if old.startswith(key + ":") else old for old in lines]
    else:
        lines.append(line)
    return VALID + "".join(lines)


CASES = {
    "yaml syntax": (case("  plugin: breakout\n", "  plugin: [breakout\n"), "",
                    "YAML syntax error"),
    "duplicate key": (case("    gain: -0.5\n", "    gain: -0.5\n    gain: 2  # <-\n"),
                      "units.distance.gain", "duplicate key (first defined at line 10)"),
    "unknown key": (case("    gain: -0.5\n", "    gian: -0.5  # <-\n"), "units.distance.gian",
                    "unknown key (allowed: description, switch, kind, perception, reference, gain, output)"),
    "wrong type": (case("    gain: -0.5\n", "    gain: fast  # <-\n"), "units.distance.gain",
                   "expected a number, got the string 'fast'"),
    "missing field": (case("  negative: LEFT\n", ""), "actuator.negative", "missing required key"),
    "bad output function": (case("{function: proportional, limit: [-1, 1]}",
                                 "{function: proportionl}  # <-"),
                            "units.distance.output.function",
                            "invalid value 'proportionl' (allowed: proportional, limit, "
                            "integrator, leaky_integrator, sign, latch, cycle, choose, selector, ecoli)"),
    "bad limit": (case("limit: [-1, 1]}", "limit: [1, -1]}  # <-"), "units.distance.output",
                  "low < high"),
    "unknown plugin": (case("  plugin: breakout\n", "  plugin: brekout  # <-\n"),
                       "perception.plugin", "unknown perception plugin 'brekout' (allowed: "),
    "unknown plugin parameter": (case("  plugin: breakout\n",
                                      "  plugin: breakout\n  params: {no_such: 1}  # <-\n"),
                                 "perception.params.no_such", "unknown key (allowed: "),
    "signal retired in 0.2": (case("{paddle_x: 1.0, landing_x: -1.0}}",
                                   "{paddle_x: 1.0, target_x: -1.0}}  # <-"),
                              "units.distance.perception.signals.target_x",
                              "signal 'target_x' of perception 'breakout' was retired: the "
                              "contact offset and the loop breaker are units"),
    "unknown signal": (case("{paddle_x: 1.0, landing_x", "{padle_x: 1.0, landing_x"),
                       "units.distance.perception.signals.padle_x",
                       "unknown signal 'padle_x' of perception 'breakout' (allowed: "),
    "unknown env id": (case("  id: BreakoutNoFrameskip-v4\n", "  id: Breakout-v9  # <-\n"),
                       "env.id", "unknown environment id 'Breakout-v9' (did you mean: "),
    "bad env kwarg": (case("  id: BreakoutNoFrameskip-v4\n",
                           "  id: BreakoutNoFrameskip-v4\n  kwargs: {obs_type: ram}  # <-\n"),
                      "env.kwargs.obs_type", "invalid value 'ram' (allowed: rgb, grayscale)"),
    "reference to a missing unit": (case("{unit: distance}", "{unit: distanse}  # <-"),
                                    "units.press.reference.unit",
                                    "unknown unit 'distanse' (allowed: distance)"),
    "two reference sources": (case("{unit: distance}", "{unit: distance, value: 2}  # <-"),
                              "units.press.reference", "give exactly one of value, unit, signal"),
    "cycle": (case("    reference: 0\n", "    reference: {unit: press}  # <-\n"),
              "units.distance.reference.unit", "references form a cycle: distance -> press -> distance"),
    # fan-in references
    "sum reads a missing unit": (case("{unit: distance}", "{units: {distanse: 0.5}}  # <-"),
                                 "units.press.reference.units.distanse",
                                 "unknown unit 'distanse' (allowed: distance)"),
    "sum reads an unknown signal": (case("{unit: distance}",
                                         "{units: {distance: 1}, signals: {landng_x: 1}}  # <-"),
                                    "units.press.reference.signals.landng_x",
                                    "unknown signal 'landng_x' of perception 'breakout'"),
    "sum mixed with unit": (case("{unit: distance}", "{unit: distance, units: {distance: 1}}  # <-"),
                            "units.press.reference", "a sum takes units: and signals: mappings, "
                            "not unit:"),
    "sum reads itself": (case("{unit: distance}", "{units: {distance: 1, press: 1}}  # <-"),
                         "units.press.reference.units.press", "a unit cannot read its own output"),
    "cycle through a sum": (case("    reference: 0\n", "    reference: {units: {press: 2}}  # <-\n"),
                            "units.distance.reference.units.press",
                            "references form a cycle: distance -> press -> distance"),
    # the perceptual hierarchy
    "perceives a missing unit": (case("perception: press_rate", "perception: {units: {distanse: 1}}"
                                      "  # <-"), "units.press.perception.units.distanse",
                                 "unknown unit 'distanse' (allowed: distance)"),
    "perceives itself": (case("perception: press_rate", "perception: {units: {press: 1}}  # <-"),
                         "units.press.perception.units.press", "a unit cannot perceive itself"),
    "perceptions form a cycle": (
        case("perception: press_rate", "perception: {units: {distance: 1}}").replace(
            "{signals: {paddle_x: 1.0, landing_x: -1.0}}",
            "{signals: {paddle_x: 1.0}, units: {press: -1.0}}  # <-"),
        "units.distance.perception.units.press",
        "perceptions form a cycle: distance -> press -> distance"),
    "perceives nothing": (case("perception: press_rate", "perception: {signals: {}}  # <-"),
                          "units.press.perception", "give signals or units (or both)"),
    # output functions from the registry
    "function parameter out of range": (case("{function: proportional, limit: [-1, 1]}",
                                             "{function: leaky_integrator, slow: 0.5}  # <-"),
                                        "units.distance.output.slow",
                                        "0.5 is out of range (allowed: at least 1.0)"),
    "function parameter missing": (case("{function: proportional, limit: [-1, 1]}",
                                        "{function: leaky_integrator}  # <-"),
                                   "units.distance.output.slow", "missing required key"),
    "parameter of another function": (case("{function: proportional, limit: [-1, 1]}",
                                           "{function: sign, limit: [-1, 1]}  # <-"),
                                      "units.distance.output.limit",
                                      "unknown key (allowed: dead_band, band_edge)"),
    "negative dead band": (case("{function: proportional, limit: [-1, 1]}",
                                "{function: sign, dead_band: -1}  # <-"),
                           "units.distance.output.dead_band", "dead_band must be >= 0, got -1"),
    "latch trigger is an unknown signal": (case("{function: proportional, limit: [-1, 1]}",
                                                "{function: latch, trigger: servd}  # <-"),
                                           "units.distance.output.trigger",
                                           "unknown signal 'servd' of perception 'breakout'"),
    "selector input reads a missing unit": (
        case("{unit: distance}", "distance\n    output: {function: selector, by: paddle_x, "
             "inputs: [drive, {unit: distanse}]}  # <-").replace("reference: distance",
                                                                   "reference: 0"),
        "units.press.output.inputs[1].unit", "unknown unit 'distanse' (allowed: distance)"),
    "ecoli range empty": (case("{function: proportional, limit: [-1, 1]}",
                               "{function: ecoli, low: 2, high: 1}  # <-"),
                          "units.distance.output", "ecoli needs low < high"),
    "unknown action": (case("  positive: RIGHT\n", "  positive: UP  # <-\n"), "actuator.positive",
                       "action 'UP' is not one of BreakoutNoFrameskip-v4's actions (allowed: "
                       "NOOP, FIRE, RIGHT, LEFT)"),
    "bad unit name": (case("  press:\n", "  2press:  # <-\n").replace("{unit: distance}", "0"),
                      "units.2press", "invalid name '2press'"),
    # look-ahead (lookahead:)
    "unknown forward model": (look("    model: paddle_respons  # <-\n"), "lookahead.catch.model",
                              "unknown forward model 'paddle_respons' (allowed: "
                              "opponent_margin, paddle_response, paddle_window)"),
    "bad forward model parameter": (look("    params: {step_px: -2}  # <-\n"),
                                    "lookahead.catch.params.step_px",
                                    "-2 is out of range (allowed: more than 0)"),
    "unknown forward model parameter": (look("    params: {stepx: 5}  # <-\n"),
                                        "lookahead.catch.params.stepx",
                                        "unknown key (allowed: step_px, follow, sticky, "),
    "horizon too long": (look("    horizon: 9  # <-\n"), "lookahead.catch.horizon",
                         "9 is out of range (allowed: 1 to 4)"),
    "no candidates": (look("    candidates: {}  # <-\n"), "lookahead.catch.candidates",
                      "at least 1"),
    "candidate named active": (look("    candidates: {active: 0, right: 1}  # <-\n"),
                               "lookahead.catch.candidates",
                               "a candidate may not be named 'active'"),
    "candidate press not a number": (look("    candidates: {rest: none}  # <-\n"),
                                     "lookahead.catch.candidates.rest", "expected an integer"),
    "look-ahead signal that is not a candidate": (
        case("    reference: 0\n", "    reference: {signal: catch.up}  # <-\n")
        + LOOKAHEAD, "units.distance.reference.signal",
        "unknown signal 'catch.up' of perception 'breakout' (allowed: "),
}


def expected_line(text: str) -> int:
    for number, line in enumerate(text.splitlines(), start=1):
        if "# <-" in line:
            return number
    return 0


@pytest.mark.parametrize("name", list(CASES))
def test_each_error_names_file_line_and_key(name, write_yaml, capsys):
    text, key, message = CASES[name]
    path = write_yaml(text)
    assert main(["validate", str(path)]) == 2
    out = capsys.readouterr()
    lines = out.err.strip().splitlines()
    line = expected_line(text)
    prefix = f"{path}:{line}: {key}" if line else f"{path}:"
    matching = [entry for entry in lines if entry.startswith(prefix) and message in entry]
    assert matching, f"expected a line starting {prefix!r} containing {message!r}, got {lines}"
    assert "Traceback" not in out.err


def test_missing_field_names_the_line_of_the_parent(write_yaml, capsys):
    path = write_yaml(CASES["missing field"][0])
    main(["validate", str(path)])
    err = capsys.readouterr().err
    assert f"{path}:15: actuator.negative: missing required key" in err


def test_several_problems_are_all_reported_one_line_each(write_yaml, capsys):
    text = case("    gain: -0.5\n", "    gian: -0.5\n").replace("positive: RIGHT", "positive: UP")
    path = write_yaml(text.replace("plugin: breakout", "plugin: breakout\n  params: {}"))
    text = path.read_text()
    assert main(["validate", str(path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "gian" in err[0]  # structure errors stop before cross-checks
    path.write_text(VALID.replace("positive: RIGHT", "positive: UP").replace("{unit: distance}",
                                                                             "{unit: nowhere}"))
    assert main(["validate", str(path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 2 and all(line.startswith(f"{path}:") for line in err)


def test_valid_spec_passes(write_yaml, capsys):
    assert main(["validate", str(write_yaml(VALID))]) == 0
    assert "ok (2 units in 2 levels" in capsys.readouterr().out


def test_missing_file_is_one_line(capsys):
    assert main(["validate", "no/such/file.yaml"]) == 2
    assert capsys.readouterr().err.strip() == "no/such/file.yaml: (top level): file not found"


def test_not_a_mapping(write_yaml, capsys):
    assert main(["validate", str(write_yaml("- just\n- a list\n"))]) == 2
    assert "the file must be a mapping" in capsys.readouterr().err


def test_subprocess_exit_code_and_no_traceback(write_yaml):
    path = write_yaml(CASES["cycle"][0])
    result = run_pct("validate", str(path))
    assert result.returncode == 2
    assert "references form a cycle" in result.stderr
    assert "Traceback" not in result.stderr and "Traceback" not in result.stdout
