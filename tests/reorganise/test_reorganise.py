"""Online reorganisation on the real emulator (short Breakout episodes).

- it reads no reward: the same run with the reward zeroed learns the same parameters, and
  keeps the same best point (best.yaml);
- a spec without the section plays exactly as before, and so does a retuned hierarchy
  whose values did not move; a retuned gain, limit or weight plays what a spec written
  with that value plays; a candidate input written at weight 0 adds nothing until the walk
  moves its weight;
- a run resumes after its last finished episode and ends as an uninterrupted one does, its
  best point too (a run written before the ``measured`` column included);
- after a last episode that ``revert`` rejects, learnt.yaml holds the best's values, where
  the walk goes on from;
  its learnt spec is a copy that `pct eval` plays;
- a gate's ``outside`` weight counts the closed steps at that weight (0: as without it);
- ``settle`` slows the walk after episodes below its threshold, reading no reward, and
  resumes as an uninterrupted run;
- bad ``reorganisation:`` values are one-line errors naming file:line:key.
"""

from __future__ import annotations

import csv
import json
import math
from dataclasses import replace
from pathlib import Path

import gymnasium as gym
import pytest
from hypothesis import given
from hypothesis import strategies as st
from support import HIERARCHIES, one_line_error, pct_inprocess

from pct_core.binding.check import check_spec, load_checked_spec
from pct_core.binding.envs import make_env
from pct_core.control.reorganise import Reorganiser, over_limit
from pct_core.control.units import ControlUnit, Proportional
from pct_core.evaluation.plan import make_plan
from pct_core.play.agent import Agent
from pct_core.play.reorganise import play_reorganising
from pct_core.play.runner import run_episode
from pct_core.plugins.registry import load_plugins
from pct_core.reorganisation.best import best_row, start_row
from pct_core.reorganisation.session import (
    BEST_FILE,
    CSV_FILE,
    LEARNT_FILE,
    RUN_FILE,
    EpisodeRow,
    Reorganisation,
    ReorganiseSettings,
)
from pct_core.spec.load import load_spec
from pct_core.spec.model import ReorganisationOverLimit

pytestmark = pytest.mark.slow(seconds=16)

BREAKOUT = HIERARCHIES / "breakout.yaml"
SECTION = """
reorganisation:
  units: [distance, direction, position, press]
  parameters:
    gain: {low: 0.005, high: 20.0}
  leak: 0.05
  every: 10
  rate: 0.2
  seed: 3
"""
FRAMES = 1500
"""Frames per episode: enough for the hand-tuned tree to score and for ~100 e-coli steps."""


class ZeroReward(gym.RewardWrapper):
    """The game's reward replaced by 0 (what the agent side sees; the emulator plays on)."""

    def reward(self, reward):  # noqa: ANN001, ANN201 - gymnasium's signature
        return 0.0


def spec_file(tmp_path: Path, text: str = SECTION, name: str = "breakout-reorg.yaml") -> Path:
    path = tmp_path / name
    path.write_text(BREAKOUT.read_text(encoding="utf-8") + text, encoding="utf-8")
    return path


def settings(spec: Path, out: Path, episodes: int) -> ReorganiseSettings:
    return ReorganiseSettings(spec=str(spec), protocol="paper", episodes=episodes, out=out,
                              seed=1000, max_frames=FRAMES)


@pytest.fixture(scope="module")
def registry():
    return load_plugins()


GATE = "  gate: {signal: steps_to_landing, below: 1.5}\n  every: 2\n"
"""Measured only on the steps the ball reaches the paddle's row, an e-coli step every 2 of them."""


@pytest.mark.parametrize("gate", ["", GATE], ids=["every-step", "gated"])
def test_zeroed_reward_learns_the_same_parameters(tmp_path, registry, gate):
    spec = spec_file(tmp_path, SECTION.replace("  every: 10\n", "") + gate if gate else SECTION)
    real = Reorganisation(settings(spec, tmp_path / "real", 2), registry).run()
    zero = Reorganisation(settings(spec, tmp_path / "zero", 2), registry,
                          env_wrapper=ZeroReward).run()
    assert sum(row.score for row in real) > 0  # the real run did see reward ...
    assert all(row.score == 0 for row in zero)  # ... the zeroed one none
    assert [row.values for row in zero] == [row.values for row in real]
    assert [row.intrinsic_error for row in zero] == [row.intrinsic_error for row in real]
    assert (tmp_path / "zero" / BEST_FILE).read_text() == (tmp_path / "real" / BEST_FILE
                                                           ).read_text()
    assert _best(tmp_path / "zero") == _best(tmp_path / "real")
    written = load_spec(spec).spec.units
    assert real[-1].values != {f"{u}.gain": written[u].gain
                               for u in ("distance", "direction", "position", "press")}


def actions_of(agent: Agent, checked, reorganiser: Reorganiser | None = None,
               seed: int = 1000) -> list[int]:
    """The actions ``agent`` plays in one short paper-protocol episode (with ``reorganiser``
    observing, if given)."""
    actions: list[int] = []
    env = make_env(checked.spec.env)
    try:
        if reorganiser is None:
            run_episode(env, agent, seed, noop_max=30, max_frames=FRAMES,
                        observer=lambda step, frame, action, *rest: actions.append(action))
        else:
            act = agent.act

            def recording(frame):  # noqa: ANN001, ANN202
                actions.append(act(frame))
                return actions[-1]
            agent.act = recording  # type: ignore[method-assign]
            play_reorganising(env, agent, reorganiser, seed, 0, noop_max=30, max_frames=FRAMES)
    finally:
        env.close()
    return actions


def test_a_spec_without_the_section_plays_as_before(tmp_path, registry):
    plain_plan, plain = make_plan(str(BREAKOUT), "paper", registry=registry)
    with_plan, with_section = make_plan(str(spec_file(tmp_path)), "paper", registry=registry)
    assert "reorganisation" not in plain_plan.spec_data  # absent: the dump, the hash unchanged
    assert with_plan.spec_hash == plain_plan.spec_hash  # eval ignores the section
    before = actions_of(Agent(plain), plain)
    assert len(before) > 1000 and len(set(before)) >= 3
    assert actions_of(Agent(with_section), with_section) == before
    # a walk that never moves (rate 0) rebuilds every unit's fused step every 10 steps
    still = spec_file(tmp_path, SECTION.replace("rate: 0.2", "rate: 0.0"), "still.yaml")
    checked = check_spec(load_spec(still), registry)
    agent = Agent(checked)
    reorganiser = Reorganiser(checked.spec.reorganisation, agent.hierarchy)
    assert actions_of(agent, checked, reorganiser) == before
    assert reorganiser.reorganisations >= 100
    # and a walk that moves does change the play
    agent = Agent(with_section)
    moving = Reorganiser(with_section.spec.reorganisation, agent.hierarchy)
    assert actions_of(agent, with_section, moving) != before


@pytest.mark.parametrize("kind, key, value, edit", [
    ("gain", None, 0.7, ("gain: 0.5\n", "gain: 0.7\n")),
    ("limit", None, 9.0, ("limit: [-12.0, 12.0]", "limit: [-9.0, 9.0]")),
])
def test_a_retuned_hierarchy_plays_what_its_values_written_in_play(tmp_path, registry, kind,
                                                                   key, value, edit):
    text = BREAKOUT.read_text(encoding="utf-8")
    assert text.count(edit[0]) == 1
    written = tmp_path / "written.yaml"
    written.write_text(text.replace(*edit), encoding="utf-8")
    target = load_checked_spec(str(written), registry)
    original = load_checked_spec(str(BREAKOUT), registry)
    agent = Agent(original)
    agent.hierarchy.retune({("distance", kind, key): value})
    assert agent.hierarchy.parameter("distance", kind, key) == value
    assert actions_of(agent, original) == actions_of(Agent(target), target)


def test_a_retuned_weight_plays_what_the_weight_written_in_plays(tmp_path, registry):
    text = BREAKOUT.read_text(encoding="utf-8")
    old = "reference: {signals: {landing_x: 1.0}, units: {aim: -1.0}}"
    assert text.count(old) == 1
    edited = text.replace("    perception: paddle_x\n    " + old,
                          "    perception: {signals: {paddle_x: 0.8}}\n    " + old)
    assert edited != text
    written = tmp_path / "written.yaml"
    written.write_text(edited, encoding="utf-8")
    target = load_checked_spec(str(written), registry)
    original = load_checked_spec(str(BREAKOUT), registry)
    agent = Agent(original)
    agent.hierarchy.retune({("distance", "weight", "paddle_x"): 0.8})
    assert actions_of(agent, original) == actions_of(Agent(target), target)


def _rows(out: Path) -> list[list[str]]:
    with open(out / CSV_FILE, newline="", encoding="utf-8") as handle:
        return list(csv.reader(handle))


def _best(out: Path) -> dict:
    return json.loads((out / RUN_FILE).read_text(encoding="utf-8"))["best"]


TREE_GAINS = tuple(f"{u}.gain" for u in ("distance", "direction", "position", "press"))


def test_a_run_resumes_after_its_last_finished_episode(tmp_path):
    spec = spec_file(tmp_path)
    original = spec.read_text(encoding="utf-8")
    common = ("--protocol", "paper", "--seed", "1000", "--max-frames", str(FRAMES))
    whole, parts = tmp_path / "whole", tmp_path / "parts"
    result = pct_inprocess("reorganise", str(spec), *common, "--episodes", "2", "--out", str(whole),
                           timeout=300)
    assert result.returncode == 0, result.stderr
    assert pct_inprocess("reorganise", str(spec), *common, "--episodes", "1", "--out", str(parts),
                         timeout=300).returncode == 0
    assert len(_rows(parts)) == 2  # the header and episode 0
    resumed = pct_inprocess("reorganise", str(spec), *common, "--episodes", "2", "--out",
                            str(parts), timeout=300)
    assert resumed.returncode == 0, resumed.stderr
    assert "resuming after episode 0" in resumed.stdout
    assert _rows(parts) == _rows(whole)
    assert (parts / LEARNT_FILE).read_text() == (whole / LEARNT_FILE).read_text()
    # the best point is the row of lowest intrinsic error, kept across the resume: here it is
    # episode 0, played before the resume, not the last (the case this checks)
    header, *rows = _rows(whole)
    errors = [float(row[header.index("intrinsic_error")]) for row in rows]
    best = errors.index(min(errors))
    assert best < len(rows) - 1
    assert _best(parts) == _best(whole) and _best(whole)["episode"] == best
    assert (parts / BEST_FILE).read_text() == (whole / BEST_FILE).read_text()
    kept = load_spec(whole / BEST_FILE).spec
    for name in TREE_GAINS:
        unit = name.split(".")[0]
        assert kept.units[unit].gain == float(rows[best][header.index(name)])
    assert f"best: episode {best} " in result.stdout
    assert spec.read_text(encoding="utf-8") == original  # the original untouched
    learnt = load_spec(whole / LEARNT_FILE).spec
    for unit in ("distance", "direction", "position", "press"):
        assert learnt.units[unit].gain == float(rows[-1][header.index(f"{unit}.gain")])
    # a different run into the same directory is refused, in one line
    other = pct_inprocess("reorganise", str(spec), *common, "--episodes", "3", "--walk-seed", "9",
                          "--out", str(whole))
    assert "walk_seed" in one_line_error(other)
    # the learnt spec is a spec pct eval plays
    played = pct_inprocess("eval", str(whole / LEARNT_FILE), "--protocol", "paper",
                           "--episodes", "1", "--max-frames", "300", "--workers", "1", "--out",
                           str(tmp_path / "eval"), "--no-plot", timeout=300)
    assert played.returncode == 0, played.stderr
    played = pct_inprocess("eval", str(whole / BEST_FILE), "--protocol", "paper",
                           "--episodes", "1", "--max-frames", "300", "--workers", "1", "--out",
                           str(tmp_path / "eval-best"), "--no-plot", timeout=300)
    assert played.returncode == 0, played.stderr


def test_a_run_written_before_the_measured_column_resumes_and_gets_its_best(tmp_path):
    spec = spec_file(tmp_path)
    common = ("--protocol", "paper", "--seed", "1000", "--max-frames", str(FRAMES))
    whole, old = tmp_path / "whole", tmp_path / "old"
    for out, episodes in ((whole, "2"), (old, "1")):
        assert pct_inprocess("reorganise", str(spec), *common, "--episodes", episodes, "--out",
                             str(out), timeout=300).returncode == 0
    # make ``old`` what a run before best.yaml wrote: no measured column, no best.yaml
    header, *rows = _rows(old)
    drop = header.index("measured")
    with open(old / CSV_FILE, "w", newline="", encoding="utf-8") as handle:
        csv.writer(handle, lineterminator="\n").writerows(
            [cell for i, cell in enumerate(row) if i != drop] for row in (header, *rows))
    (old / BEST_FILE).unlink()
    again = pct_inprocess("reorganise", str(spec), *common, "--episodes", "1", "--out",
                          str(old), timeout=300)
    assert again.returncode == 0 and "nothing to play" in again.stdout, again.stderr
    assert _best(old)["episode"] == 0 and _best(old)["measured"] is None
    assert (old / BEST_FILE).exists()
    resumed = pct_inprocess("reorganise", str(spec), *common, "--episodes", "2", "--out",
                            str(old), timeout=300)
    assert resumed.returncode == 0, resumed.stderr
    assert (old / BEST_FILE).read_text() == (whole / BEST_FILE).read_text()
    assert [row[:drop] + row[drop + 1:] for row in _rows(old)[1:]] == \
        [row[:drop] + row[drop + 1:] for row in _rows(whole)[1:]]
    assert _rows(old)[1][drop] == "" and _rows(old)[2][drop] == _rows(whole)[2][drop]


def _row(episode: int, error: float, measured: int | None) -> EpisodeRow:
    return EpisodeRow(episode=episode, seed=1000 + episode, score=0.0, frames=10, steps=10,
                      end_reason="max_frames", intrinsic_error=error, tumbles=0,
                      reorganisations=0, measured=measured)


def test_the_best_point_is_the_lowest_error_of_an_episode_that_measured_a_step():
    # episode 1 measured nothing (its error 0.0 says nothing); of the equal 2.0, the earliest
    rows = [_row(0, 3.0, 40), _row(1, 0.0, 0), _row(2, 2.0, 5), _row(3, 2.0, 9),
            _row(4, 2.5, None)]
    assert best_row(rows).episode == 2
    assert best_row(rows[:2]).episode == 0
    assert best_row([_row(0, 1.0, None)]).episode == 0  # a row from before the column counts
    assert best_row([_row(0, 0.0, 0)]) is None


@pytest.mark.parametrize("section, key, words", [
    ("units: [nope]\n  parameters: {gain: {low: 0.01, high: 2}}", "reorganisation.units[0]",
     "unknown unit 'nope' (allowed: loop,"),
    ("units: [press]\n  parameters: {gain: {low: 0.01, high: 2}}\n  leak: 2",
     "reorganisation.leak", "out of range"),
    ("units: [press]\n  parameters: {}", "reorganisation.parameters",
     "give at least one of gain, limit, weights"),
    ("units: [press]\n  parameters: {limit: {low: 1, high: 20}}", "reorganisation.units[0]",
     "no output limit"),
    ("units: [position]\n  parameters: {gain: {low: 0.1, high: 2}}",
     "reorganisation.parameters.gain", "outside the bounds [0.1, 2]"),
    ("units: [press]\n  parameters: {gain: {low: 2, high: 1}}",
     "reorganisation.parameters.gain", "low must be < high"),
    ("levels: [9]\n  parameters: {gain: {low: 0.01, high: 2}}", "reorganisation.levels[0]",
     "no unit is at level 9"),
    ("units: [press]\n  levels: [1]\n  parameters: {gain: {low: 0.01, high: 2}}",
     "reorganisation", "give exactly one of units, levels"),
    ("units: [press]\n  parameters: {gain: {low: 0.01, high: 2}}\n  every: 0",
     "reorganisation.every", "out of range"),
    # a switch's gain is its comparison's sign: the learnt copy would not load (issue 25 audit)
    ("units: [loop]\n  parameters: {gain: {low: 0.01, high: 2}}", "reorganisation.units[0]",
     "unit 'loop' is a switch"),
])
def test_bad_values_are_one_line_errors(tmp_path, section, key, words):
    spec = spec_file(tmp_path, f"\nreorganisation:\n  {section}\n")
    line = len(BREAKOUT.read_text(encoding="utf-8").splitlines()) + 2
    for command in ("validate", "reorganise"):
        args = ((command, str(spec)) if command == "validate" else
                (command, str(spec), "--protocol", "paper", "--episodes", "1", "--out",
                 str(tmp_path / "out")))
        message = one_line_error(pct_inprocess(*args))
        assert message.startswith(f"{spec}:"), message
        where, _, rest = message.partition(": ")
        assert int(where.rsplit(":", 1)[1]) >= line - 1, message
        assert rest.startswith(key + ":") or rest.startswith(key + " "), message
        assert words in message, message
    assert not (tmp_path / "out" / CSV_FILE).exists()


def test_a_spec_without_the_section_cannot_reorganise(tmp_path):
    message = one_line_error(pct_inprocess("reorganise", str(BREAKOUT), "--protocol", "paper",
                                           "--episodes", "1", "--out", str(tmp_path / "out")))
    assert "no reorganisation: section" in message


def test_the_walk_keeps_its_heading_while_the_error_falls_and_tumbles_when_it_rises(tmp_path,
                                                                                    registry):
    section = ("\nreorganisation:\n  units: [press]\n  parameters: {gain: {low: 0.01, high: "
               "100.0}}\n  measure: absolute\n  leak: 1.0\n  every: 1\n  rate: 0.3\n"
               "  error_scale: 1.0\n")
    checked = check_spec(load_spec(spec_file(tmp_path, section)), registry)
    agent = Agent(checked)
    walk = Reorganiser(checked.spec.reorganisation, agent.hierarchy)
    walk.start_episode(0)
    press = agent.hierarchy.units["press"]
    gains = [press.gain]
    for error in (1.0, 0.5, 0.25, 3.0):
        press.error = error
        walk.observe()
        gains.append(press.gain)
    steps = [math.log(b / a) for a, b in zip(gains, gains[1:])]
    # the step is rate * e / (e + error_scale): 0.15 at error 1, 0.1 at 0.5, 0.06 at 0.25
    assert [abs(s) for s in steps[:3]] == pytest.approx([0.15, 0.1, 0.06])
    assert steps[0] * steps[1] > 0 and steps[1] * steps[2] > 0  # falling: the same heading
    assert walk.tumbles == 1 and abs(steps[3]) == pytest.approx(0.3 * 3 / 4)  # rose: tumbled
    assert walk.values() == {"press.gain": press.gain}
    # the same seed and episode replay the same walk
    again = Agent(checked)
    replay = Reorganiser(checked.spec.reorganisation, again.hierarchy)
    replay.start_episode(0)
    for error in (1.0, 0.5, 0.25, 3.0):
        again.hierarchy.units["press"].error = error
        replay.observe()
    assert replay.values() == walk.values()


def test_the_intrinsic_reference_rests_the_walk_and_drives_it_by_the_error_above(tmp_path,
                                                                                 registry):
    section = ("\nreorganisation:\n  units: [press]\n  parameters: {gain: {low: 0.01, high: "
               "100.0}}\n  measure: absolute\n  leak: 1.0\n  every: 1\n  rate: 0.3\n"
               "  error_scale: 1.0\n  reference: 2.0\n")
    checked = check_spec(load_spec(spec_file(tmp_path, section)), registry)
    agent = Agent(checked)
    walk = Reorganiser(checked.spec.reorganisation, agent.hierarchy)
    walk.start_episode(0)
    press = agent.hierarchy.units["press"]
    start = press.gain
    for error in (0.5, 2.0, 1.0):  # at or below the reference: the gain stays as written
        press.error = error
        walk.observe()
    assert press.gain == start
    press.error = 3.0  # 1 above the reference: rate * 1 / (1 + error_scale)
    walk.observe()
    assert abs(math.log(press.gain / start)) == pytest.approx(0.15)


def _started_walk(tmp_path: Path, registry, section: str):
    """The reorganiser of the spec with ``section`` appended, its episode 0 started; (walk,
    the hierarchy's units)."""
    checked = check_spec(load_spec(spec_file(tmp_path, section)), registry)
    agent = Agent(checked)
    walk = Reorganiser(checked.spec.reorganisation, agent.hierarchy)
    walk.start_episode(0)
    return walk, agent.hierarchy.units


def test_error_of_measures_every_walk_on_the_units_it_names(tmp_path, registry):
    section = ("\nreorganisation:\n  units: [distance, press]\n  together: true\n"
               "  error_of: [distance]\n  parameters: {gain: {low: 0.001, high: 100.0}}\n"
               "  measure: absolute\n  leak: 1.0\n  every: 1000\n")
    walk, units = _started_walk(tmp_path, registry, section)
    units["distance"].error, units["press"].error = -4.0, 100.0
    walk.observe()
    assert walk.group_errors() == {"all": 4.0}  # distance's error alone, not press's
    assert [k.name for k in walk.knobs] == ["distance.gain", "press.gain"]
    bad = spec_file(tmp_path, section.replace("[distance]\n", "[nowhere]\n"), "bad.yaml")
    message = one_line_error(pct_inprocess("validate", str(bad)))
    assert "reorganisation.error_of[0]" in message and "unknown unit 'nowhere'" in message


def test_error_of_factors_weigh_each_unit_s_error_at_open_and_closed_steps(tmp_path, registry):
    section = ("\nreorganisation:\n  units: [press]\n  parameters: {gain: {low: 0.01, high: "
               "100.0}}\n  measure: absolute\n  leak: 1.0\n  every: 1000\n"
               "  error_of: {distance: {closed: 0}, press: {open: 0, closed: 2}, position: 0.5}\n"
               "  gate: {unit: loop, above: 0.5, outside: 0.25}\n")
    walk, units = _started_walk(tmp_path, registry, section)
    # (loop's output, distance's, press's and position's errors): a closed step, an open one
    for output, errors in ((-1.0, (-40.0, 3.0, 4.0)), (1.0, (-5.0, 70.0, 2.0))):
        units["loop"].output = output
        units["distance"].error, units["press"].error, units["position"].error = errors
        walk.observe()
    closed, opened = 2 * 3.0 + 0.5 * 4.0, 5.0 + 0.5 * 2.0  # distance only open, press only closed
    assert walk.mean_error == pytest.approx((0.25 * closed + opened) / 1.25)
    assert walk.measures() == {"press": pytest.approx(opened)}  # leak 1: the last step's term


def test_over_limit_factors_weigh_each_term_at_open_and_closed_steps(tmp_path, registry):
    """``{open: 0, closed: 2, limit: 1}``: press's drive beyond +-1 counts only at the closed
    steps (each at the gate's outside weight); position's term at both, its own limit +-2."""
    section = ("\nreorganisation:\n  units: [press]\n  parameters: {gain: {low: 0.01, high: "
               "100.0}}\n  measure: absolute\n  leak: 1.0\n  every: 1000\n"
               "  error_of: {distance: 1}\n  gate: {unit: loop, above: 0.5, outside: 0.25}\n"
               "  over_limit: {press: {open: 0, closed: 2, limit: 1.0}, position: 0.5}\n")
    walk, units = _started_walk(tmp_path, registry, section)
    press, position = units["press"], units["position"]
    # (loop's output, distance's, press's and position's errors): a closed step, an open one
    for output, errors in ((-1.0, (-4.0, 3.0, 1e3)), (1.0, (5.0, 7.0, -1e3))):
        units["loop"].output = output
        units["distance"].error, press.error, position.error = errors
        walk.observe()
        assert over_limit(position) > 1.0
        if output < 0:
            closed = 4.0 + 2 * over_limit(press, 1.0) + 0.5 * over_limit(position)
            assert over_limit(press, 1.0) == pytest.approx(abs(press.gain * 3.0) - 1.0)
    opened = 5.0 + 0.5 * over_limit(position)  # press's drive (7 x its gain) not counted
    assert walk.mean_error == pytest.approx((0.25 * closed + opened) / 1.25)
    assert walk.measures() == {"press": pytest.approx(opened)}  # leak 1: the last step's term


def test_error_of_dumps_in_its_shortest_form_and_reads_back_the_same(tmp_path):
    for written, dumped in (("[distance, press]", ["distance", "press"]),
                            ("{distance: 2, press: {open: 0}}",
                             {"distance": 2.0, "press": {"open": 0.0, "closed": 1.0}})):
        gate = "{signal: ball_x, above: 1, outside: 0.1}"
        spec = load_spec(spec_file(tmp_path, SECTION + f"  error_of: {written}\n  gate: {gate}\n"))
        data = spec.spec.model_dump(mode="json")
        # a list dumps as the list it was before factors existed: the spec's hash is unchanged
        assert data["reorganisation"]["error_of"] == dumped
        section = spec.spec.reorganisation
        assert type(section).model_validate(data["reorganisation"]) == section


def _refused(spec: Path, key: str, words: str) -> str:
    """`pct validate` refuses ``spec`` with exit code 2 and one line whose key is ``key`` and
    which says ``words``; that line."""
    result = pct_inprocess("validate", str(spec))
    assert result.returncode == 2
    message = one_line_error(result)
    _, _, rest = message.partition(": ")
    assert rest.startswith(key + ":") or rest.startswith(key + " "), message
    assert words in message, message
    return message


@pytest.mark.parametrize("error_of, gate, key, words", [
    ("{distance: 0, press: 0}", "", "reorganisation", "every factor is 0"),
    ("{distance: {closed: 0}}", "", "reorganisation",
     "distance: open and closed factors differ, but without a gate every step is open"),
    ("{press: {open: 0}}", "\n  gate: {signal: ball_x, above: 1}", "reorganisation",
     "a closed factor above 0 needs the gate's outside above 0"),
    ("{nowhere: 1}", "", "reorganisation.error_of.nowhere", "unknown unit 'nowhere'"),
    ("{distance: -1}", "", "reorganisation.error_of.distance",
     "-1 is out of range (allowed: 0.0 to 1000.0)"),
    ("{distance: {opn: 1}}", "", "reorganisation.error_of.distance.opn",
     "unknown key (allowed: open, closed)"),
    ("{distance: yes}", "", "reorganisation.error_of.distance",
     "expected a number or a mapping, got the boolean true"),
    ("[distance, distance]", "", "reorganisation.error_of", "must be distinct"),
    ("distance", "", "reorganisation.error_of", "got the string 'distance' (a list: [distance])"),
])
def test_bad_error_of_factors_are_one_line_errors(tmp_path, error_of, gate, key, words):
    _refused(spec_file(tmp_path, SECTION + f"  error_of: {error_of}{gate}\n"), key, words)


OVER = ("\nreorganisation:\n  units: [distance, position]\n  together: true\n"
        "  error_of: [press]\n  parameters: {gain: {low: 0.001, high: 100.0}, limit: {low: 0.5, "
        "high: 50.0}}\n  leak: 1.0\n  every: 1000\n  over_limit: {distance: 2, position: 0.5}\n")


@pytest.mark.parametrize("measure", ["absolute", "squared"])
def test_over_limit_adds_each_unit_s_drive_beyond_its_limit_in_half_widths(tmp_path, registry,
                                                                            measure):
    walk, units = _started_walk(tmp_path, registry, OVER + f"  measure: {measure}\n")
    distance, position = units["distance"], units["position"]  # limits +-12 and +-2
    power = 1 if measure == "absolute" else 2
    # (distance's error, position's, press's) -> the drive beyond each limit, in half-widths
    for errors, beyond in (((30.0, -60.0, 3.0), (0.25, (60 * position.gain - 2) / 2)),
                           ((-24.0, 24.0, -3.0), (0.0, 0.0)),  # at and inside the limits
                           ((-48.0, 0.0, 0.0), (1.0, 0.0))):
        distance.error, position.error, units["press"].error = errors
        walk.observe()
        press = abs(errors[2]) ** power
        assert walk.measures()["all"] == pytest.approx(
            press + 2 * beyond[0] ** power + 0.5 * beyond[1] ** power)
    # a reorganised limit is the limit read: distance's half-width 12 -> 24
    agent_hierarchy = walk.hierarchy
    agent_hierarchy.retune({("distance", "limit", None): 24.0})
    distance.error, position.error, units["press"].error = -96.0, 0.0, 0.0
    walk.observe()
    assert walk.measures()["all"] == pytest.approx(2 * ((48.0 - 24.0) / 24.0) ** power)


@pytest.mark.parametrize("measure", ["absolute", "squared"])
def test_over_limit_s_own_limit_measures_a_unit_without_one(tmp_path, registry, measure):
    """``limit: L`` measures press's drive (press has no output limit) beyond +-L; ``open: 0``
    leaves it out of the open steps (here every step: there is no gate), so only the terms
    with an open factor count."""
    section = OVER.replace("{distance: 2, position: 0.5}", "{press: {limit: 1.5, open: 3}, "
                           "position: {open: 0, closed: 1}}")
    walk, units = _started_walk(tmp_path, registry, section + f"  measure: {measure}\n")
    press = units["press"]
    power = 1 if measure == "absolute" else 2
    assert press.function.high == math.inf  # the term's limit is the measure's only
    for error in (0.5, -1.0, 3.0, -6.0, 40.0):
        units["distance"].error, units["position"].error, press.error = 0.0, 1e3, error
        walk.observe()
        beyond = max(abs(press.gain * error) - 1.5, 0.0) / 1.5
        assert over_limit(press, 1.5) == pytest.approx(beyond)
        assert walk.measures()["all"] == pytest.approx(abs(error) ** power
                                                       + 3 * beyond ** power)


@given(gain=st.floats(-50, 50), error=st.floats(-1e3, 1e3), limit=st.floats(0.01, 60))
def test_over_limit_beyond_a_given_limit_is_the_drive_past_plus_or_minus_it(gain, error,
                                                                             limit):
    unit = ControlUnit("u", gain, Proportional())
    unit.error = error
    beyond = over_limit(unit, limit)
    assert beyond == pytest.approx(max(abs(gain * error) - limit, 0.0) / limit,
                                   rel=1e-9, abs=1e-9)


@given(gain=st.floats(-50, 50), error=st.floats(-1e3, 1e3), low=st.floats(-30, 29),
       width=st.floats(0.01, 60))
def test_over_limit_is_zero_inside_the_limit_and_grows_with_the_drive_beyond_it(gain, error,
                                                                                 low, width):
    high = low + width
    unit = ControlUnit("u", gain, Proportional(low, high))
    unit.error = error
    drive, beyond = gain * error, over_limit(unit)
    assert beyond >= 0.0
    if low <= drive <= high:
        assert beyond == 0.0
    else:
        nearest = high if drive > high else low
        assert beyond == pytest.approx(abs(drive - nearest) / (width / 2), rel=1e-9, abs=1e-9)


@pytest.mark.parametrize("over, key, words", [
    ("{nowhere: 1}", "reorganisation.over_limit.nowhere", "unknown unit 'nowhere' (allowed: "),
    ("{loop: 1}", "reorganisation.over_limit.loop", "unit 'loop' is a switch"),
    ("{press: 1}", "reorganisation.over_limit.press", "unit 'press' has no output limit its "
     "drive could pass (a limit of one of: proportional, limit, or give the term a `limit`)"),
    ("{distance: 0}", "reorganisation.over_limit.distance", "both factors are 0"),
    ("{distance: {open: 0, closed: 0}}", "reorganisation.over_limit.distance",
     "both factors are 0"),
    ("{distance: .nan}", "reorganisation.over_limit.distance", "finite"),
    ("{distance: yes}", "reorganisation.over_limit.distance",
     "expected a number or a mapping, got the boolean true"),
    ("{press: {limit: 0}}", "reorganisation.over_limit.press.limit", "(allowed: more than 0.0"),
    ("{press: {limit: .inf}}", "reorganisation.over_limit.press.limit", "finite"),
    ("{press: {limits: 2}}", "reorganisation.over_limit.press.limits", "limit"),
    ("{}", "reorganisation.over_limit", "at least 1 item"),
    ("[distance]", "reorganisation.over_limit", "mapping"),
])
def test_bad_over_limit_is_a_one_line_error(tmp_path, over, key, words):
    _refused(spec_file(tmp_path, SECTION + f"  over_limit: {over}\n"), key, words)


def test_a_hierarchy_built_without_the_checks_still_refuses_a_unit_without_a_limit(tmp_path,
                                                                                   registry):
    checked = check_spec(load_spec(spec_file(tmp_path)), registry)
    section = checked.spec.reorganisation.model_copy(
        update={"over_limit": {"press": ReorganisationOverLimit(open=1.0, closed=1.0)}})
    with pytest.raises(ValueError, match="over_limit: unit 'press' has no output limit"):
        Reorganiser(section, Agent(checked).hierarchy)


def _gated_press_walk(tmp_path: Path, registry, leak: float, gate: str):
    """A walk of press's gain on its absolute error, gated by the switch ``loop``'s output
    (``gate``'s other keys added), an e-coli step every 2 open steps; (walk, units, gain)."""
    section = ("\nreorganisation:\n  units: [press]\n  parameters: {gain: {low: 0.01, high: "
               f"100.0}}}}\n  measure: absolute\n  leak: {leak}\n  every: 2\n  rate: 0.3\n"
               f"  error_scale: 1.0\n  gate: {{unit: loop, above: 0.5{gate}}}\n")
    walk, units = _started_walk(tmp_path, registry, section)
    return walk, units, units["press"].gain


def test_the_gate_measures_only_the_steps_it_opens_and_every_counts_them(tmp_path, registry):
    walk, units, start = _gated_press_walk(tmp_path, registry, 1.0, "")
    # (the switch loop's output, press's error): closed, open, closed (a huge error), open
    for output, error in ((-1.0, 50.0), (1.0, 1.0), (0.0, 99.0), (1.0, 3.0)):
        units["loop"].output, units["press"].error = output, error
        walk.observe()
    assert walk.steps == 4 and walk.measured_steps == 2
    assert walk.mean_error == pytest.approx(2.0)  # (1 + 3) / 2: the closed steps are not seen
    assert walk.reorganisations == 1  # every: 2 counts the measured steps
    # leak 1: the measure is the last open step's error, 3: a step of 0.3 * 3 / 4
    assert abs(math.log(units["press"].gain / start)) == pytest.approx(0.3 * 3 / 4)


def test_the_gate_s_outside_weight_counts_the_closed_steps_and_every_still_counts_open_ones(
        tmp_path, registry):
    walk, units, start = _gated_press_walk(tmp_path, registry, 0.5, ", outside: 0.25")
    # (the switch loop's output, press's error): closed, open, closed, open
    measures = []
    for output, error in ((-1.0, 8.0), (1.0, 4.0), (0.0, 12.0), (1.0, 2.0)):
        units["loop"].output, units["press"].error = output, error
        walk.observe()
        measures.append(walk.measures()["press"])
    assert walk.steps == 4 and walk.measured_steps == 2  # the open steps
    # weighted: (0.25 * 8 + 4 + 0.25 * 12 + 2) / (0.25 + 1 + 0.25 + 1)
    assert walk.mean_error == pytest.approx(11.0 / 2.5)
    assert walk.group_errors() == {"press": pytest.approx(11.0 / 2.5)}
    # the running measure: the first step sets it, then leak 0.5 times the step's weight
    assert measures == pytest.approx([8.0, 6.0, 6.75, 4.375])
    assert walk.reorganisations == 1  # every: 2 counts the open steps
    assert abs(math.log(units["press"].gain / start)) == pytest.approx(0.3 * 4.375 / 5.375)


def test_a_gate_s_outside_of_0_plays_as_the_gate_without_it(tmp_path, registry):
    runs = []
    for gate in ("{signal: steps_to_landing, below: 1.5}",
                 "{signal: steps_to_landing, below: 1.5, outside: 0}"):
        section = SECTION.replace("  every: 10\n", "") + f"  gate: {gate}\n  every: 2\n"
        checked = check_spec(load_spec(spec_file(tmp_path, section)), registry)
        agent = Agent(checked)
        walk = Reorganiser(checked.spec.reorganisation, agent.hierarchy)
        env = make_env(checked.spec.env)
        try:
            play_reorganising(env, agent, walk, 1000, 0, noop_max=30, max_frames=FRAMES)
        finally:
            env.close()
        runs.append((walk.values(), walk.mean_error, walk.measured_steps, walk.tumbles))
    assert runs[0] == runs[1] and runs[0][2] > 0


def test_a_signal_gate_opens_on_the_steps_its_signal_says(tmp_path, registry):
    section = SECTION.replace("  every: 10\n", "") + GATE
    checked = check_spec(load_spec(spec_file(tmp_path, section)), registry)
    agent = Agent(checked)
    walk = Reorganiser(checked.spec.reorganisation, agent.hierarchy)
    act, opened = agent.act, []

    def counting(frame):  # noqa: ANN001, ANN202 - the signal as the perceiver gave it
        action = act(frame)
        opened.append(agent.signals["steps_to_landing"] < 1.5)
        return action
    agent.act = counting  # type: ignore[method-assign]
    env = make_env(checked.spec.env)
    try:
        play_reorganising(env, agent, walk, 1000, 0, noop_max=30, max_frames=FRAMES)
    finally:
        env.close()
    assert 0 < walk.measured_steps == sum(opened) < walk.steps == len(opened)
    assert walk.reorganisations == walk.measured_steps // 2


@pytest.mark.parametrize("gate, key, words", [
    ("{signal: nope, below: 1}", "reorganisation.gate.signal", "unknown signal 'nope'"),
    ("{unit: nope, above: 0}", "reorganisation.gate.unit", "unknown unit 'nope'"),
    ("{signals: {ball_x: 1, nope: 1}, above: 0}", "reorganisation.gate.signals.nope",
     "unknown signal 'nope'"),
    ("{signal: ball_x}", "reorganisation.gate", "give exactly one of above, below"),
    ("{signal: ball_x, unit: loop, above: 1}", "reorganisation.gate",
     "exactly one of signal, unit, or a sum"),
    ("{signal: ball_x, above: 1, below: 2}", "reorganisation.gate", "(got: above, below)"),
    ("{signal: ball_x, abve: 1}", "reorganisation.gate.abve", ""),
    ("{signal: ball_x, above: yes}", "reorganisation.gate.above", ""),
    ("{signal: ball_x, above: 1, outside: 2}", "reorganisation.gate.outside",
     "2 is out of range (allowed: 0.0 to 1.0)"),
    ("{signal: ball_x, above: 1, outside: -0.1}", "reorganisation.gate.outside",
     "out of range (allowed: 0.0 to 1.0)"),
    ("{signal: ball_x, above: 1, outside: .nan}", "reorganisation.gate.outside", ""),
])
def test_bad_gates_are_one_line_errors(tmp_path, gate, key, words):
    spec = spec_file(tmp_path, SECTION + f"  gate: {gate}\n")
    line = len(BREAKOUT.read_text(encoding="utf-8").splitlines()) + len(SECTION.splitlines()) + 1
    assert _refused(spec, key, words).partition(": ")[0] == f"{spec}:{line}"


def test_levels_and_together_group_the_units(tmp_path, registry):
    base = "\nreorganisation:\n  {}\n  parameters: {{gain: {{low: 0.001, high: 100.0}}}}\n"
    checked = check_spec(load_spec(spec_file(tmp_path, base.format("units: [distance, press]\n"
                                                                   "  together: true"))),
                         registry)
    walk = Reorganiser(checked.spec.reorganisation, Agent(checked).hierarchy)
    assert list(walk.group_errors()) == ["all"]
    assert [k.name for k in walk.knobs] == ["distance.gain", "press.gain"]
    levels = Agent(checked).hierarchy.levels
    top = max(levels.values())
    checked = check_spec(load_spec(spec_file(tmp_path, base.format(f"levels: [{top}]"),
                                             "levels.yaml")), registry)
    walk = Reorganiser(checked.spec.reorganisation, Agent(checked).hierarchy)
    assert list(walk.group_errors()) == [f"level{top}"]
    assert {k.unit for k in walk.knobs} == {u for u, level in levels.items() if level == top}


def test_a_level_s_switches_do_not_reorganise(tmp_path, registry):
    from pct_core.play.reorganise import switch_units

    checked = check_spec(load_spec(spec_file(tmp_path, "\nreorganisation:\n  levels: [1]\n"
                                             "  parameters: {gain: {low: 0.001, high: 100.0}}\n")),
                         registry)
    switches = switch_units(checked)
    levels = Agent(checked).hierarchy.levels
    assert "loop" in switches and levels["loop"] == 1
    walk = Reorganiser(checked.spec.reorganisation, Agent(checked).hierarchy, fixed=switches)
    assert walk.knobs and not {k.unit for k in walk.knobs} & switches


def test_eval_agent_reorganising_plays_what_pct_reorganise_plays(tmp_path):
    """`pct eval --agent reorganising` reorganises while it plays, episode by episode from the
    spec's values: its episode with seed 0 is episode 0 of `pct reorganise --seed 0`."""
    spec = spec_file(tmp_path)
    frames = ("--max-frames", str(FRAMES))
    run = pct_inprocess("reorganise", str(spec), "--protocol", "paper", "--episodes", "1", "--seed",
                        "0", *frames, "--out", str(tmp_path / "reorg"), timeout=300)
    assert run.returncode == 0, run.stderr
    header, row = _rows(tmp_path / "reorg")
    played = pct_inprocess("eval", "--agent", "reorganising", str(spec), "--protocol", "paper",
                           "--episodes", "1", "--seed", "0", *frames, "--workers", "1", "--out",
                           str(tmp_path / "eval"), "--no-plot", timeout=300)
    assert played.returncode == 0, played.stderr
    with open(tmp_path / "eval" / "episodes.csv", newline="", encoding="utf-8") as handle:
        (episode,) = list(csv.DictReader(handle))
    assert float(episode["score"]) == float(row[header.index("score")])
    assert int(episode["frames"]) == int(row[header.index("frames")])
    # its spec hash is not the hierarchy's: the section changes how it plays
    plain = pct_inprocess("eval", str(spec), "--protocol", "paper", "--episodes", "1", "--seed",
                          "0", *frames, "--workers", "1", "--out", str(tmp_path / "eval"),
                          "--no-plot")
    assert plain.returncode == 2 and "Traceback" not in plain.stderr


def test_limits_and_weights_reorganise_and_are_written_into_the_learnt_spec(tmp_path,
                                                                           registry):
    """distance's perception is written `perception: paddle_x`: its learnt weight is written
    as the mapping it now needs."""
    section = ("\nreorganisation:\n  units: [distance]\n  parameters:\n"
               "    limit: {low: 1.0, high: 50.0}\n    weights: {low: -3.0, high: 3.0}\n"
               "  every: 10\n  rate: 0.2\n  seed: 1\n")
    spec = spec_file(tmp_path, section)
    out = tmp_path / "out"
    (row,) = Reorganisation(settings(spec, out, 1), registry).run()
    assert set(row.values) == {"distance.limit", "distance.weight.paddle_x"}
    assert row.values["distance.limit"] != 12.0 and row.values["distance.weight.paddle_x"] != 1.0
    learnt = load_spec(out / LEARNT_FILE).spec.units["distance"]
    low, high = learnt.output.limit
    assert (high - low) / 2 == pytest.approx(row.values["distance.limit"])
    assert (high + low) / 2 == pytest.approx(0.0)
    assert learnt.perception.signals == {"paddle_x": row.values["distance.weight.paddle_x"]}
    # the learnt spec plays what the run's last values play
    checked = check_spec(load_spec(out / LEARNT_FILE), registry)
    agent = Agent(checked)
    assert agent.hierarchy.parameter("distance", "limit") == pytest.approx(
        row.values["distance.limit"])


def test_a_candidate_input_of_weight_0_adds_nothing_until_the_walk_moves_it(tmp_path,
                                                                             registry):
    """position perceives paddle_x and the candidate ball_x at weight 0: as written it plays
    what the shipped tree plays; reorganising its weights moves the candidate's off 0, and the
    learnt spec writes both."""
    shipped = "    perception: paddle_x\n    reference: {units: {direction: 1.0, aim: -1.0}"
    candidate = shipped.replace("perception: paddle_x",
                                "perception: {signals: {paddle_x: 1.0, ball_x: 0.0}}")
    text = BREAKOUT.read_text(encoding="utf-8")
    assert text.count(shipped) == 1
    section = ("\nreorganisation:\n  units: [position]\n  error_of: [distance]\n"
               "  parameters:\n    weights: {low: -2.0, high: 2.0}\n  measure: absolute\n"
               "  reference: 2.0\n  every: 4\n  rate: 0.3\n  seed: 0\n"
               "  gate: {signal: steps_to_landing, below: 1.5}\n")
    path = tmp_path / "candidates.yaml"
    path.write_text(text.replace(shipped, candidate), encoding="utf-8")
    plain = check_spec(load_spec(BREAKOUT), registry)
    written = check_spec(load_spec(path), registry)
    assert actions_of(Agent(written), written) == actions_of(Agent(plain), plain)
    path.write_text(text.replace(shipped, candidate) + section, encoding="utf-8")
    out = tmp_path / "out"
    (row,) = Reorganisation(settings(path, out, 1), registry).run()
    assert set(row.values) == {"position.weight.paddle_x", "position.weight.ball_x"}
    assert row.values["position.weight.ball_x"] != 0.0
    learnt = load_spec(out / LEARNT_FILE).spec.units["position"].perception.signals
    assert learnt == {"paddle_x": row.values["position.weight.paddle_x"],
                      "ball_x": row.values["position.weight.ball_x"]}


SETTLED = "  settle: {below: 1000000.0, episodes: 0.001}\n"
"""Every measured episode counts: after the first the rate falls a thousandfold."""


def test_settle_slows_the_walk_after_episodes_below_its_threshold_and_reads_no_reward(
        tmp_path, registry):
    free = Reorganisation(settings(spec_file(tmp_path), tmp_path / "free", 2), registry).run()
    spec = spec_file(tmp_path, SECTION + SETTLED, "settled.yaml")
    settled = Reorganisation(settings(spec, tmp_path / "settled", 2), registry).run()
    zero = Reorganisation(settings(spec, tmp_path / "zero", 2), registry,
                          env_wrapper=ZeroReward).run()
    assert settled[0] == free[0]  # nothing before episode 0: the full rate
    assert all(row.measured for row in settled)

    def moved(row: EpisodeRow, start: dict[str, float]) -> float:
        return max(abs(math.log(abs(row.values[k]) / abs(start[k]))) for k in start)
    # episode 1 steps at rate 0.2 / 1001: each of its e-coli steps moves by at most that
    bound = settled[1].reorganisations * 0.2 / 1001
    assert 0 < moved(settled[1], settled[0].values) <= bound * (1 + 1e-9)
    assert moved(free[1], free[0].values) > 10 * bound  # at the full rate it moves far more
    # a threshold the episode's error is above: it does not count, the full rate again
    above = spec_file(tmp_path, SECTION + SETTLED.replace("1000000.0", "0.001"), "above.yaml")
    assert Reorganisation(settings(above, tmp_path / "above", 2), registry).run() == free
    # no reward in it: the zeroed run learns the same, step for step
    assert sum(row.score for row in settled) > 0 and all(row.score == 0 for row in zero)
    assert [row.values for row in zero] == [row.values for row in settled]


@pytest.mark.parametrize(("history", "expected"), [
    ([], 0),
    ([(4.0, 5)], 1),
    ([(9.0, 5), (4.0, 5), (4.9, 5)], 2),  # 9 is not below 5: it halves 0
    ([(4.0, 5), (5.0, 5)], 0),  # below, not at: 1 // 2
    ([(4.0, 5)] * 5 + [(9.0, 5)], 2),  # one episode above halves 5 ...
    ([(4.0, 5)] * 5 + [(9.0, 5)] * 3, 0),  # ... a few in a row end it
    ([(4.0, 5), (4.0, 5), (0.0, 0), (3.0, 5)], 2),  # one that measured nothing never counts
    ([(3.0, None), (4.0, 3)], 2),  # a row written before the measured column counts
])
def test_the_count_adds_episodes_below_the_threshold_and_halves_on_one_above(history, expected):
    from pct_core.reorganisation.settle import rate_factor, streak
    from pct_core.spec.model import ReorganisationSettle
    settle = ReorganisationSettle(below=5.0, episodes=2.0)
    assert streak(settle, history) == expected
    assert rate_factor(settle, history) == pytest.approx(1.0 / (1.0 + expected / 2.0))
    assert rate_factor(None, history) == 1.0


@pytest.mark.parametrize(("settle", "key", "words"), [
    ("{below: 0, episodes: 2}", "reorganisation.settle.below", "out of range"),
    ("{below: 5, episodes: 0}", "reorganisation.settle.episodes", "out of range"),
    ("{below: 5}", "reorganisation.settle.episodes", "required"),
    ("{below: 5, episodes: 2, near: 3}", "reorganisation.settle.near", "unknown key"),
])
def test_bad_settles_are_one_line_errors(tmp_path, settle, key, words):
    spec = spec_file(tmp_path, SECTION + f"  settle: {settle}\n")
    message = one_line_error(pct_inprocess("validate", str(spec)))
    assert message.startswith(f"{spec}:") and f" {key}: " in message, message
    assert words in message, message


def _resumed_as_whole(spec: Path, tmp_path: Path, registry, episodes: int) -> list:
    """Run ``spec`` for ``episodes`` at once (in ``whole``) and in two parts, the second a
    resume (in ``parts``); assert both give the same rows and CSV; the whole run's rows."""
    whole = Reorganisation(settings(spec, tmp_path / "whole", episodes), registry).run()
    Reorganisation(settings(spec, tmp_path / "parts", episodes - 1), registry).run()
    parts = Reorganisation(settings(spec, tmp_path / "parts", episodes), registry).run()
    assert parts == whole
    assert _rows(tmp_path / "parts") == _rows(tmp_path / "whole")
    return whole


def test_a_settled_run_resumes_as_an_uninterrupted_one(tmp_path, registry):
    # episode 1's rate comes from episode 0's row, read back
    _resumed_as_whole(spec_file(tmp_path, SECTION + SETTLED, "settled.yaml"), tmp_path,
                      registry, 2)


TUMBLE_SECTION = ("\nreorganisation:\n  units: [press]\n  parameters: {gain: {low: 0.01, high: "
                  "100.0}}\n  measure: absolute\n  leak: 1.0\n  every: 1\n  rate: 0.3\n"
                  "  error_scale: 1.0\n")
"""One walk of press's gain whose measure is the last step's error (leak 1, a step every step)."""


def _walk_on(tmp_path: Path, registry, errors: list[float], tumble: str | None,
             seed: int = 0) -> tuple[Reorganiser, list[float]]:
    """A walk of press's gain (``tumble`` written in the section, or left out) fed ``errors``
    one step at a time; the walk and press's gain after each step (the start first)."""
    section = TUMBLE_SECTION + (f"  tumble: {tumble}\n" if tumble is not None else "")
    checked = check_spec(load_spec(spec_file(tmp_path, section, f"tumble-{tumble}.yaml")),
                         registry)
    agent = Agent(checked)
    walk = Reorganiser(checked.spec.reorganisation, agent.hierarchy, seed=seed)
    walk.start_episode(0)
    press = agent.hierarchy.units["press"]
    gains = [press.gain]
    for error in errors:
        press.error = error
        walk.observe()
        gains.append(press.gain)
    return walk, gains


FLAT = [5.0] * 8
"""A plateau: the same error every step, as a paddle that never moves gives."""


def test_a_flat_measure_tumbles_unless_falls_and_keeps_its_heading_under_rises(tmp_path,
                                                                              registry):
    rises, kept = _walk_on(tmp_path, registry, FLAT, "rises")
    flat, tumbled = _walk_on(tmp_path, registry, FLAT, "unless_falls")
    assert rises.tumbles == 0  # the measure never rose: one heading all along
    assert flat.tumbles == len(FLAT) - 1  # every step after the first compares an equal one
    size = 0.3 * 5 / 6  # rate * e / (e + error_scale), the same step under either rule
    for gains in (kept, tumbled):
        steps = [math.log(b / a) for a, b in zip(gains, gains[1:])]
        assert [abs(s) for s in steps] == pytest.approx([size] * len(FLAT))
    heading = [math.copysign(1.0, math.log(b / a)) for a, b in zip(tumbled, tumbled[1:])]
    assert len(set(heading)) == 2  # a one-dimensional walk that tumbles turns back sometimes
    straight = [math.copysign(1.0, math.log(b / a)) for a, b in zip(kept, kept[1:])]
    assert len(set(straight)) == 1


def test_a_falling_measure_keeps_its_heading_and_a_rising_one_tumbles_under_both(tmp_path,
                                                                                 registry):
    errors = [4.0, 3.0, 2.0, 1.0, 6.0]
    for tumble in ("rises", "unless_falls"):
        walk, gains = _walk_on(tmp_path, registry, errors, tumble)
        steps = [math.log(b / a) for a, b in zip(gains, gains[1:])]
        assert all(a * b > 0 for a, b in zip(steps[:4], steps[1:4])), tumble  # falling: kept
        assert walk.tumbles == 1, tumble  # the rise to 6 only


def test_the_default_tumble_is_rises_and_plays_the_same_step_for_step(tmp_path, registry):
    errors = [2.0, 2.0, 1.0, 1.0, 3.0, 3.0, 0.5, 0.5, 0.5]
    default, by_default = _walk_on(tmp_path, registry, errors, None, seed=4)
    rises, by_rises = _walk_on(tmp_path, registry, errors, "rises", seed=4)
    flat, by_flat = _walk_on(tmp_path, registry, errors, "unless_falls", seed=4)
    assert load_spec(spec_file(tmp_path, SECTION)).spec.reorganisation.tumble == "rises"
    assert by_default == by_rises and default.tumbles == rises.tumbles == 1
    assert flat.tumbles == 1 + 5 and by_flat != by_rises  # the five equal steps tumble too
    again, replayed = _walk_on(tmp_path, registry, errors, "unless_falls", seed=4)
    assert replayed == by_flat  # the same seed and episode replay the same walk


def test_bad_tumbles_are_one_line_errors(tmp_path):
    spec = spec_file(tmp_path, SECTION + "  tumble: flat\n")
    message = one_line_error(pct_inprocess("validate", str(spec)))
    assert message.startswith(f"{spec}:") and " reorganisation.tumble: " in message, message
    assert "invalid value 'flat' (allowed: rises, unless_falls)" in message, message


def test_a_run_that_tumbles_unless_it_falls_resumes_as_an_uninterrupted_one(tmp_path,
                                                                            registry):
    spec = spec_file(tmp_path, SECTION + "  tumble: unless_falls\n", "unless-falls.yaml")
    _resumed_as_whole(spec, tmp_path, registry, 2)
    # the same directory with the other rule is another run: refused in one line
    other = pct_inprocess("reorganise", str(spec_file(tmp_path)), "--protocol", "paper",
                          "--episodes", "2", "--seed", "1000", "--max-frames", str(FRAMES),
                          "--out", str(tmp_path / "whole"))
    assert "reorganisation" in one_line_error(other)


def _ending(episode: int, error: float, measured: int | None = 5) -> EpisodeRow:
    return EpisodeRow(episode=episode, seed=1000 + episode, score=0.0, frames=1, steps=1,
                      end_reason="game_over", intrinsic_error=error, tumbles=0,
                      reorganisations=0, measured=measured, values={"press.gain": episode})


@pytest.mark.parametrize(("errors", "above", "expected"), [
    ([], 2.0, None),  # the first episode: the spec's own values
    ([4.0, 9.0], None, 1),  # no revert: where the last ended
    ([4.0, 9.0], 2.0, 0),  # 9 > 2 x 4: back to the best
    ([4.0, 8.0], 2.0, 1),  # 8 is not above 2 x 4
    ([4.0, 3.0, 70.0, 70.0], 2.0, 1),  # the best so far is episode 1
    ([0.0, 9.0], 2.0, 1),  # an episode that measured nothing (row 0 below) is never the best
])
def test_revert_starts_from_the_best_episode_after_a_bad_last_one(errors, above, expected):
    rows = [_ending(i, e, 0 if e == 0.0 else 5) for i, e in enumerate(errors)]
    start = start_row(rows, above)
    assert (start.episode if start is not None else None) == expected


@pytest.mark.parametrize(("errors", "below", "expected"), [
    ([27.4, 78.5], 4.5, 1),  # the best (27.4) was never good: no going back onto the plateau
    ([4.0, 9.0], 4.5, 0),  # the best was below 4.5: back to it
    ([4.5, 9.5], 4.5, 1),  # "below" is strict
    ([27.4, 78.5], None, 0),  # without below: any best
])
def test_revert_below_goes_back_only_to_a_best_that_was_good(errors, below, expected):
    rows = [_ending(i, e) for i, e in enumerate(errors)]
    start = start_row(rows, 2.0, below)
    assert start is not None and start.episode == expected


def test_a_reverting_run_reverts_and_resumes_as_an_uninterrupted_one(tmp_path, registry):
    # above 1.0001: nearly every episode worse than the best starts from the best's values
    spec = spec_file(tmp_path, SECTION + "  revert: {above: 1.0001}\n", "revert.yaml")
    whole = _resumed_as_whole(spec, tmp_path, registry, 3)
    free = Reorganisation(settings(spec_file(tmp_path), tmp_path / "free", 3), registry).run()
    assert [r.values for r in free[:2]] == [r.values for r in whole[:2]]  # the same so far
    reverted = start_row(whole[:2], 1.0001)
    assert reverted is not None and reverted.episode == 0  # episode 1 was worse than 0 ...
    assert whole[2].values != free[2].values  # ... so episode 2 started elsewhere


def test_learnt_yaml_is_where_the_walk_goes_on_from_after_a_revert(tmp_path, registry):
    # above 1.0001: episode 1 measures worse than episode 0 (the test above), so after two
    # episodes the walk goes back to episode 0's values, and learnt.yaml says so
    spec = spec_file(tmp_path, SECTION + "  revert: {above: 1.0001}\n", "revert.yaml")
    out = tmp_path / "two"
    rows = Reorganisation(settings(spec, out, 2), registry).run()
    home = start_row(rows, 1.0001)
    assert home is not None and home.episode == 0 and rows[1].values != rows[0].values
    learnt = load_spec(out / LEARNT_FILE).spec
    for name, value in rows[0].values.items():
        assert learnt.units[name.split(".")[0]].gain == value  # episode 0's, not the last
    assert (out / LEARNT_FILE).read_text().startswith("# The walk went back: episode 1's ")
    assert (out / LEARNT_FILE).read_text().split("\n", 1)[1] == \
        (out / BEST_FILE).read_text().split("\n", 1)[1]  # the best point's values
    assert json.loads((out / RUN_FILE).read_text())["learnt_episode"] == 0
    # a run that wrote the last episode's values (before this rule) gets them mended when
    # its command is run again, and nothing else changes
    before = {name: (out / name).read_text() for name in (CSV_FILE, LEARNT_FILE, BEST_FILE)}
    command = json.loads((out / RUN_FILE).read_text())["command"]
    (out / LEARNT_FILE).write_text("# the last episode's values\n", encoding="utf-8")
    again = replace(settings(spec, out, 2), command="pct reorganise (run again)")
    assert Reorganisation(again, registry).run() == rows
    assert {name: (out / name).read_text() for name in before} == before
    assert json.loads((out / RUN_FILE).read_text())["command"] == command  # the run's own


@pytest.mark.parametrize(("revert", "key"), [("{above: 0.5}", "above"),
                                            ("{above: 2, below: -1}", "below"),
                                            ("{above: 2, below: .nan}", "below")])
def test_bad_reverts_are_one_line_errors(tmp_path, revert, key):
    spec = spec_file(tmp_path, SECTION + f"  revert: {revert}\n")
    message = one_line_error(pct_inprocess("validate", str(spec)))
    assert message.startswith(f"{spec}:") and f" reorganisation.revert.{key}: " in message, \
        message
