"""Tunable parameters: paths, ranges and the one-line errors for bad ones (exit 2)."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from pct_core.cli import main
from pct_core.spec.load import load_spec
from pct_core.tuning.params import parse_path, parse_range_option, tunable_params
from pct_core.tuning.spec_text import format_number, replace_values
from support import HIERARCHIES, pct_inprocess

V5 = HIERARCHIES / "breakout-v5.yaml"


def _spec_with_tune(tmp_path: Path, section: str) -> Path:
    text = V5.read_text(encoding="utf-8") + "tune:\n" + section
    path = tmp_path / "tuned.yaml"
    path.write_text(text, encoding="utf-8")
    return path


def _line_of(path: Path, needle: str) -> int:
    return next(i for i, line in enumerate(path.read_text().splitlines(), 1) if needle in line)


def _tune(capsys, *args: str) -> tuple[int, list[str]]:
    code = main(["tune", *args, "--protocol", "machado", "--episodes", "1", "--no-bar"])
    err = capsys.readouterr().err.strip().splitlines()
    return code, err


@pytest.mark.parametrize("entry, message", [
    ("units.nowhere.gain: {low: 0.1, high: 1.0}", "no key 'nowhere' in units (allowed: loop, give_up"),
    ("units.distance.description: {low: 0.1, high: 1.0}", "not a numeric field"),
    ("units.distance.gain: {low: 1.0, high: 0.5}", "low must be < high"),
    ("units.distance.gain: {low: 0.0, high: 1.0, log: true}", "log needs low > 0"),
    ("units.distance.gain: {low: .nan, high: 1.0}", "finite number"),
    ("actuator.launch.enabled: {low: 0, high: 1}", "not a numeric field"),
    ("units.distance.output.limit.5: {low: 1, high: 2}", "not indexable"),
    # issue 25 (2): trial 0 played the range's edge and called it "the original values"
    ("units.distance.gain: {low: 2.0, high: 1000.0, log: true}",
     "the spec's value 0.5 is outside the range [2, 1000]; trial 0 plays the spec's own values"),
])
def test_bad_tune_entries_are_one_line_naming_file_and_line(tmp_path, capsys, entry, message):
    spec = _spec_with_tune(tmp_path, f"  {entry}\n")
    code, err = _tune(capsys, str(spec), "--out", str(tmp_path / "out"))
    assert code == 2
    assert len(err) == 1, err
    line = _line_of(spec, entry.split(":")[0])
    assert err[0].startswith(f"{spec}:{line}: tune."), err
    assert message.lower() in err[0].lower(), err
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize("option, message", [
    ("units.distance.gain=1:0.5", "low must be < high"),
    ("units.distance.gain=0:1:log", "log needs low > 0"),
    ("units.distance.gain=nan:1", "finite"),
    ("units.distance.gain=a:b", "must be numbers"),
    ("units.distance.gain", "expected PATH=LOW:HIGH"),
    ("units.distance.gain=0.1:1:lin", "expected PATH=LOW:HIGH"),
    ("actuator.positive=0:1", "not a numeric field"),
    ("actuator.deadband=0:1", "no key 'deadband' in actuator (allowed: input, positive"),
    ("units.distance.gain=0.001:0.01", "the spec's value 0.5 is outside the range [0.001, 0.01]"),
])
def test_bad_param_options_are_one_line_naming_the_option(tmp_path, capsys, option, message):
    code, err = _tune(capsys, str(V5), "--param", option, "--out", str(tmp_path / "out"))
    assert code == 2
    assert len(err) == 1, err
    assert err[0].startswith(f"pct tune: error: --param {option}: "), err
    assert message.lower() in err[0].lower(), err


def test_nothing_to_tune_is_an_error(tmp_path, capsys):
    code, err = _tune(capsys, str(V5), "--out", str(tmp_path / "out"))
    assert code == 2 and len(err) == 1 and "nothing to tune" in err[0]


def test_the_tune_section_is_ignored_by_the_other_commands(tmp_path):
    spec = _spec_with_tune(tmp_path, "  units.distance.gain: {low: 0.1, high: 1.0, log: true}\n")
    result = pct_inprocess("run", str(spec), "--max-frames", "200")
    assert result.returncode == 0, result.stderr
    plain = pct_inprocess("run", str(V5), "--max-frames", "200")
    assert result.stdout.split("score")[1].split()[0] == plain.stdout.split("score")[1].split()[0]


def test_paths_ranges_and_normalised_coordinates(tmp_path):
    spec = _spec_with_tune(tmp_path, "  units.distance.gain: {low: 0.1, high: 10.0, log: true}\n"
                           "  perception.params.max_bounces: {low: 6, high: 18}\n")
    text = spec.read_text(encoding="utf-8")  # a whole-number plugin parameter, written out
    spec.write_text(text.replace("    aim_spread: 2.0", "    max_bounces: 12\n    aim_spread: 2.0"),
                    encoding="utf-8")
    params = tunable_params(load_spec(spec), ["actuator.dead_band=0.2:1.2",
                                              "units.distance.output.limit[1]=5:20"])
    by_name = {p.name: p for p in params}
    gain = by_name["units.distance.gain"]
    assert gain.start == 0.5 and gain.log and not gain.integer
    assert gain.to_unit(1.0) == pytest.approx(0.5)
    assert gain.from_unit(0.5) == pytest.approx(1.0)
    assert gain.from_unit(2.0) == pytest.approx(10.0)  # clipped
    bounces = by_name["perception.params.max_bounces"]
    assert bounces.integer and bounces.from_unit(0.2) == 8.0
    assert by_name["actuator.dead_band"].start == 0.35
    assert by_name["units.distance.output.limit[1]"].path == ("units", "distance", "output",
                                                              "limit", 1)
    assert parse_path("a.b[2].c") == ("a", "b", 2, "c")
    with pytest.raises(ValueError):
        parse_path("a..b")
    name, rng = parse_range_option("units.press.gain=0.1:3:log")
    assert name == "units.press.gain" and rng.log and rng.high == 3.0


def test_values_are_replaced_in_place_and_comments_kept():
    text = V5.read_text(encoding="utf-8")
    data = load_spec(V5).located.data
    new = replace_values(text, data, {("units", "distance", "gain"): "0.123",
                                      ("units", "distance", "output", "limit", 1): "9.5",
                                      ("perception", "params", "aim_spread"): "2.5"})
    assert new.count("\n") == text.count("\n")
    assert "# Why these numbers" in new
    assert "    gain: 0.123\n" in new
    assert "limit: [-12.0, 9.5]" in new
    assert "aim_spread: 2.5            # a path" in new
    # a field left at its default cannot be replaced in place: the spec is written out again
    dumped = replace_values(text, data, {("actuator", "launch", "every"): "3",
                                         ("units", "press", "output", "limit"): "[-1.0, 1.0]"})
    assert "Why these numbers" not in dumped


def test_numbers_read_back_as_numbers():
    import yaml
    for value in (0.15, 1e-05, 2.5e7, 3.0, 123456789.0):
        text = format_number(value)
        assert isinstance(yaml.safe_load(text), float), text
        assert math.isclose(yaml.safe_load(text), value, rel_tol=1e-5)
    assert format_number(1500.4, integer=True) == "1500"


def test_without_optuna_the_error_says_what_to_install(monkeypatch, capsys):
    import sys
    monkeypatch.setitem(sys.modules, "optuna", None)  # `import optuna` now raises ImportError
    code, err = _tune(capsys, str(V5), "--param", "units.distance.gain=0.1:1")
    assert code == 2
    assert err == ["pct tune: error: pct tune needs Optuna, which is not installed here; "
                   "install it with pip install 'pctagent[tune]'"]
