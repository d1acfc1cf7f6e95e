"""The start specs of ``benchmarks/reorganise.py`` (issue 28's benchmarks), on shipped specs.

- ``--start explore``: every gain of the four-level tree is the one `pct explore` wrote for
  that unit in its stored ``suggested.yaml``; every other line of the shipped spec (comments,
  other units' gains) is kept, and the result, with its ``reorganisation:`` section, validates;
- the stored suggestion is found by the environment id its first line names;
- a suggestion without the tree is refused in one line naming the file;
- ``--start factor`` (the default) still writes the shipped gains times the factor;
- the script itself: a run's work directory names every option of its walk, a `pct` command
  that fails ends it in one line, a score is set beside the hand-tuned one as % only above
  0, two runs sharing the evaluations take turns on them, and a tiny run goes from start to
  results.
"""

from __future__ import annotations

import json
import subprocess
import sys
import threading
from pathlib import Path

import pytest
import yaml
from support import HIERARCHIES, ROOT, load_script

from pct_core.binding.check import load_checked_spec


BENCH = load_script(ROOT / "benchmarks" / "reorganise.py", "_reorganise_benchmark")
SECTION = BENCH.REORGANISATION.format(
    together="true", error_of="\n  error_of: [distance]", measure="absolute", error_scale=5.0,
    reference=2.0, leak=0.02, every=50, rate=0.1, walk_seed=0,
    parameters=BENCH.GAINS, gate="\n  gate: {unit: blocked, above: 0.5}",
    units=", ".join(BENCH.TREE))


def _units(text: str) -> dict:
    return yaml.safe_load(text)["units"]


@pytest.mark.parametrize(("game", "env_id"), [("freeway", "ALE/Freeway-v5"),
                                              ("skiing", "ALE/Skiing-v5")])
def test_explore_start_takes_the_suggested_tree_gains_and_keeps_the_rest(
        tmp_path: Path, game: str, env_id: str) -> None:
    suggested = BENCH.stored_suggestion(env_id)
    assert suggested == ROOT / "benchmarks" / "results" / "explore" / game / "suggested.yaml"
    gains = BENCH.suggested_gains(suggested)
    shipped = (HIERARCHIES / f"{game}.yaml").read_text(encoding="utf-8")
    section = SECTION if game == "freeway" else SECTION.replace(
        "\n  gate: {unit: blocked, above: 0.5}", "")
    text = BENCH.explore_text(HIERARCHIES / f"{game}.yaml", suggested, section)
    written, original = _units(text), _units(shipped)
    assert {u: written[u]["gain"] for u in BENCH.TREE} == gains
    assert any(written[u]["gain"] != original[u]["gain"] for u in BENCH.TREE)
    for name, unit in original.items():  # everything but the tree's gains is as shipped
        assert {k: v for k, v in written[name].items() if not (name in BENCH.TREE and k == "gain")} \
            == {k: v for k, v in unit.items() if not (name in BENCH.TREE and k == "gain")}
    assert [line for line in text.splitlines() if line.startswith("#")] == \
        [line for line in shipped.splitlines() if line.startswith("#")] + [
            line for line in section.splitlines() if line.startswith("#")]
    path = tmp_path / f"{game}-explore.yaml"
    path.write_text(text, encoding="utf-8")
    checked = load_checked_spec(path)
    assert checked.spec.name == f"{game}-explore"
    assert checked.spec.reorganisation is not None


def test_a_stored_suggestion_is_found_only_for_its_own_environment() -> None:
    assert BENCH.stored_suggestion("ALE/NoSuchGame-v5") is None
    assert BENCH.stored_suggestion("ALE/Freeway-v5") != BENCH.stored_suggestion("ALE/Skiing-v5")


def test_a_suggestion_without_the_tree_is_one_line_naming_the_file(tmp_path: Path) -> None:
    suggested = tmp_path / "suggested.yaml"
    suggested.write_text("units:\n  distance: {perception: distance, reference: 0, gain: 0.5}\n",
                         encoding="utf-8")
    with pytest.raises(SystemExit, match=rf"{suggested}: no gain for unit\(s\) direction, "
                                         r"position, press"):
        BENCH.suggested_gains(suggested)


def test_the_factor_start_is_the_shipped_gains_times_the_factor() -> None:
    text = BENCH.detuned_text(HIERARCHIES / "breakout.yaml", 0.3, "")
    written, original = _units(text), _units((HIERARCHIES / "breakout.yaml").read_text())
    for unit in BENCH.TREE:
        assert written[unit]["gain"] == pytest.approx(original[unit]["gain"] * 0.3, rel=1e-5)
    assert yaml.safe_load(text)["name"] == "breakout-detuned"


def test_the_inputs_start_replaces_a_units_perception_with_its_candidate_inputs() -> None:
    """position perceives the ball instead of the paddle, the paddle a candidate at weight 0;
    the hand-tuned gains and every other unit are kept, and the section moves weights."""
    inputs = BENCH.inputs_of("{position: {ball_x: 1.0, paddle_x: 0.0}}")
    section = SECTION.replace(BENCH.GAINS, BENCH.WEIGHTS).replace(
        "\n  gate: {unit: blocked, above: 0.5}", "")
    text = BENCH.inputs_text(HIERARCHIES / "breakout.yaml", inputs, section)
    written, original = _units(text), _units((HIERARCHIES / "breakout.yaml").read_text())
    assert written["position"]["perception"] == {"signals": {"ball_x": 1.0, "paddle_x": 0.0}}
    assert {k: v for k, v in written["position"].items() if k != "perception"} == \
        {k: v for k, v in original["position"].items() if k != "perception"}
    assert {n: u for n, u in written.items() if n != "position"} == \
        {n: u for n, u in original.items() if n != "position"}
    loaded = yaml.safe_load(text)
    assert loaded["name"] == "breakout-inputs"
    assert loaded["reorganisation"]["parameters"] == {"weights": {"low": -2.0, "high": 2.0}}


@pytest.mark.parametrize("text", ["[position]", "{position: 3}", "{position: {}}",
                                  "{position: {ball_x: yes}}", "{position: [ball_x"])
def test_bad_inputs_are_one_line_naming_the_option(text: str) -> None:
    with pytest.raises(SystemExit, match=r"^--inputs "):
        BENCH.inputs_of(text)


SPEED = ("{speed: {description: 'downhill speed, px per frame', perception: gate_vy, "
         "reference: -1.5, gain: 0}}")


def test_added_units_join_the_start_spec_and_measure_without_acting(tmp_path: Path) -> None:
    """--add-units: the unit is added to the spec's units (every shipped unit and comment
    kept, one comment line added), the spec loads, and error_of counts the unit's error."""
    units = BENCH.units_of(SPEED)
    section = SECTION.replace("\n  gate: {unit: blocked, above: 0.5}", "").replace(
        "error_of: [distance]", "error_of: {distance: 1, speed: 50}")
    plain = BENCH.explore_text(HIERARCHIES / "skiing.yaml",
                               BENCH.stored_suggestion("ALE/Skiing-v5"), section)
    text = BENCH.with_units(plain, HIERARCHIES / "skiing.yaml", units)
    written, before = _units(text), _units(plain)
    assert written["speed"] == {"description": "downhill speed, px per frame",
                                "perception": "gate_vy", "reference": -1.5, "gain": 0}
    assert {n: u for n, u in written.items() if n != "speed"} == before
    comments = [line for line in text.splitlines() if line.lstrip().startswith("#")]
    assert [line for line in comments if "(--add-units)" not in line] == [
        line for line in plain.splitlines() if line.lstrip().startswith("#")]
    assert len(comments) == len([line for line in plain.splitlines()
                                 if line.lstrip().startswith("#")]) + 1
    path = tmp_path / "skiing-explore.yaml"
    path.write_text(text, encoding="utf-8")
    checked = load_checked_spec(path)
    assert checked.spec.reorganisation.error_weights()["speed"] == (50.0, 50.0)


@pytest.mark.parametrize("text", ["[speed]", "{speed: 3}", "{}", "{speed: {gain: 0"])
def test_bad_added_units_are_one_line_naming_the_option(text: str) -> None:
    with pytest.raises(SystemExit, match=r"^--add-units "):
        BENCH.units_of(text)


def test_units_are_added_only_to_a_spec_with_a_units_line(tmp_path: Path) -> None:
    spec = tmp_path / "flow.yaml"
    with pytest.raises(SystemExit, match=rf"^{spec}: no 'units:' line"):
        BENCH.with_units("name: x\nunits: {a: {gain: 1}}\n", spec, BENCH.units_of(SPEED))
    commented = BENCH.with_units("name: x\nunits:  # the tree\n  a: {gain: 1}\n", spec,
                                 BENCH.units_of(SPEED))
    assert set(_units(commented)) == {"speed", "a"}
    with pytest.raises(SystemExit, match=rf"^{spec}: --add-units: it has unit\(s\) speed "
                                         "already"):
        BENCH.with_units("name: x\nunits:\n  speed: {gain: 1}\n", spec, BENCH.units_of(SPEED))


def test_the_work_directory_names_every_option_of_the_walk(tmp_path: Path) -> None:
    """A run of other episodes (or another suggestion) gets a directory of its own: in the same
    one `pct reorganise` went on with the other run's episodes and `pct eval` refused its
    evaluation. Runs at the defaults keep the names they had."""
    def name(*argv: str) -> str:
        return BENCH.work_name(BENCH.options().parse_args(list(argv)), "")

    assert name() == "breakout-paper-x0.3-rate0.1"
    assert name("--episodes", "50") == name()
    assert name("--episodes", "150") == "breakout-paper-x0.3-rate0.1-ep150"
    suggested = tmp_path / "suggested.yaml"
    suggested.write_text("units: {}\n", encoding="utf-8")
    other = name("--start", "explore", "--explore", str(suggested))
    assert other.startswith("breakout-paper-explore-") and other != name("--start", "explore")
    added = name("--start", "explore", "--add-units", SPEED, "--add-name", "speed")
    assert added == "breakout-paper-explore-with-speed-rate0.1"


def test_a_pct_command_that_fails_ends_the_script_in_one_line(tmp_path: Path) -> None:
    missing = str(tmp_path / "missing.yaml")
    with pytest.raises(SystemExit, match=r"^pct validate failed \(exit \d+\): pct validate "):
        BENCH.pct("validate", missing)


def test_a_score_is_set_beside_the_hand_tuned_one_the_right_way_round() -> None:
    assert BENCH.against_hand(356.7, 713.4) == " 50.0% of hand-tuned"
    assert BENCH.against_hand(-4086.4, -4065.0) == "-21.4 against hand-tuned"  # Skiing: worse
    assert BENCH.against_hand(3.0, 0.0) == "+3.0 against hand-tuned"


def test_two_runs_sharing_the_evaluations_take_turns_on_them(tmp_path: Path, capsys) -> None:
    order: list[str] = []

    def second() -> None:
        with BENCH.taking_turns(tmp_path / "shared"):
            order.append("second")

    with BENCH.taking_turns(tmp_path / "shared"):
        waiting = threading.Thread(target=second)
        waiting.start()
        waiting.join(0.5)  # it waits for the first run's lock (it would have run by now)
        order.append("first")
    waiting.join(10)
    assert order == ["first", "second"]
    assert "waiting for another run's evaluations in" in capsys.readouterr().out


def test_the_benchmark_runs_from_start_to_results(tmp_path: Path) -> None:
    """The script end to end, as the docs run it (a subprocess: the script is the point), on a
    tiny run: its own directory for 2 episodes, the four evaluations, the JSON."""
    done = subprocess.run(
        [sys.executable, str(ROOT / "benchmarks" / "reorganise.py"), "--episodes", "2",
         "--eval-episodes", "1", "--max-frames", "300", "--no-online", "--work",
         str(tmp_path / "work"), "--results", str(tmp_path / "r.json")],
        capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    results = json.loads((tmp_path / "r.json").read_text())
    assert {"hand", "before", "after", "best"} <= set(results)
    assert len(results["reorganise"]["scores"]) == 2
    assert (tmp_path / "work" / "breakout-paper-x0.3-rate0.1-cap300-ep2" / "reorganise"
            / "learnt.yaml").is_file()
