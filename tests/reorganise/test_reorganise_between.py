"""``walk: episodes``: the e-coli walk between the episodes of `pct reorganise`.

- the maths (:func:`next_values`, on rows written by hand): the first step draws a heading,
  one after a fall keeps it, one after a rise tumbles; the step is ``rate * d / (d +
  error_scale)`` long in the walk's space, from the episode stepped from (the best, after a
  revert); a bound that stops a move draws a heading that moves; with ``at_bounds:
  reflect`` a move bounces off a bound (a property test) and the walk turns back;
- on the real emulator: an episode plays the values it started with (nothing moves during
  play), the next starts one step away, a resumed run is the uninterrupted one, and the walk
  reads no reward (the same run with the reward zeroed learns the same values);
- the key is validated in one line.
"""

from __future__ import annotations

import math

import gymnasium as gym
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from support import HIERARCHIES, one_line_error, pct_inprocess

from pct_core.binding.check import load_checked_spec
from pct_core.control.reorganise import Knob, bounded_move
from pct_core.reorganisation.between import next_values
from pct_core.reorganisation.session import EpisodeRow, Reorganisation, ReorganiseSettings
from pct_core.spec.model import ReorganisationRevert

BREAKOUT = HIERARCHIES / "breakout.yaml"
SECTION = """
reorganisation:
  units: [distance, direction, position, press]
  together: true
  parameters:
    gain: {low: 0.005, high: 20.0}
  measure: absolute
  rate: 0.4
  error_scale: 5.0
  reference: 1.0
  seed: 2
  walk: episodes
  gate: {signal: steps_to_landing, below: 1.5, outside: 0.05}
"""
FRAMES = 1500
GAINS = ("distance.gain", "press.gain")


def _section(text: str = SECTION, tmp_path=None):
    path = tmp_path / "between.yaml"
    path.write_text(BREAKOUT.read_text(encoding="utf-8") + text, encoding="utf-8")
    return path


def _knobs(low: float = 0.005, high: float = 20.0) -> dict[str, list[Knob]]:
    return {"all": [Knob("distance", "gain", None, low, high),
                    Knob("press", "gain", None, low, high)]}


def _row(episode: int, error: float, values: dict[str, float]) -> EpisodeRow:
    return EpisodeRow(episode=episode, seed=1000 + episode, score=0.0, frames=1, steps=1,
                      end_reason="game_over", intrinsic_error=error, tumbles=0,
                      reorganisations=0, values=dict(values), errors={"all": error},
                      measured=5)


def _walk(section, errors: list[float], start=None) -> list[dict[str, float]]:
    """The values of each episode of a run whose episodes' errors are ``errors``."""
    values = [dict(start or {"distance.gain": 0.5, "press.gain": 1.0})]
    rows: list[EpisodeRow] = []
    for episode, error in enumerate(errors):
        rows.append(_row(episode, error, values[-1]))
        values.append(next_values(section, _knobs(), rows, seed=2))
    return values


def _step(a: dict[str, float], b: dict[str, float]) -> np.ndarray:
    return np.array([math.log(abs(b[g])) - math.log(abs(a[g])) for g in GAINS])


@pytest.fixture(scope="module")
def section(tmp_path_factory):
    return load_checked_spec(_section(tmp_path=tmp_path_factory.mktemp("between"))
                             ).spec.reorganisation


def test_a_fall_keeps_the_heading_a_rise_tumbles_and_the_step_grows_with_the_error(section):
    values = _walk(section, [11.0, 6.0, 9.0])
    steps = [_step(a, b) for a, b in zip(values, values[1:])]
    sizes = [float(np.linalg.norm(s)) for s in steps]
    # rate * d / (d + error_scale), d = error - reference, from the episode stepped from
    assert sizes == pytest.approx([0.4 * 10 / 15, 0.4 * 5 / 10, 0.4 * 8 / 13])
    headings = [s / n for s, n in zip(steps, sizes)]
    assert headings[1] == pytest.approx(headings[0])  # 6 < 11: the same heading
    assert not np.allclose(headings[2], headings[1])  # 9 > 6: a new one
    assert next_values(section, _knobs(), [], seed=2) == {}  # the first: the spec's own


def test_at_the_reference_the_walk_rests_and_unless_falls_tumbles_on_a_flat_measure(section):
    rested = _walk(section, [1.0, 1.0])
    assert rested[0] == rested[1] == rested[2]  # d = 0: no step, the values as written
    flat = section.model_copy(update={"tumble": "unless_falls"})
    rises = _walk(section, [5.0, 5.0])
    falls = _walk(flat, [5.0, 5.0])
    assert _step(rises[1], rises[2]) == pytest.approx(_step(rises[0], rises[1]))
    assert not np.allclose(_step(falls[1], falls[2]), _step(falls[0], falls[1]))


def test_after_a_revert_the_walk_steps_from_the_best_in_a_new_heading(section):
    reverting = section.model_copy(update={"revert": ReorganisationRevert(above=1.5)})
    values = _walk(reverting, [4.0, 9.0])  # 9 > 1.5 x 4: episode 2 steps from episode 0
    back = _step(values[0], values[2])
    assert float(np.linalg.norm(back)) == pytest.approx(0.4 * 3 / 8)
    assert not np.allclose(back / np.linalg.norm(back),
                           _step(values[0], values[1]) / np.linalg.norm(_step(values[0],
                                                                              values[1])))


def test_a_bound_that_stops_a_move_draws_a_heading_that_moves(section):
    rows = [_row(0, 11.0, {"distance.gain": 20.0, "press.gain": 20.0})]
    # a heading of two positive components is stopped at both upper bounds: try each seed
    # until one's first heading is, then the values still move
    for seed in range(50):
        moved = next_values(section, _knobs(), rows, seed=seed)
        free = next_values(section, _knobs(high=1e6), rows, seed=seed)
        if all(free[g] > 20.0 for g in GAINS):  # the first heading points out of the box
            assert moved != rows[0].values and all(moved[g] <= 20.0 for g in GAINS)
            return
    pytest.fail("no seed of 50 drew a heading out of both bounds")


@settings(max_examples=200, deadline=None)
@given(st.lists(st.tuples(st.floats(-5, 5), st.floats(-1, 1)), min_size=1, max_size=4),
       st.floats(0.0, 20.0))
def test_a_reflected_move_stays_inside_and_turns_back_what_it_bounced(section, points, size):
    x = np.clip(np.array([p for p, _ in points]), -1.0, 1.0)
    heading = np.array([h for _, h in points])
    low, high = np.full(len(x), -1.0), np.full(len(x), 1.0)
    reflect = section.model_copy(update={"at_bounds": "reflect"})
    moved, turned = bounded_move(reflect, x, heading, size, low, high)
    assert np.all(moved >= low) and np.all(moved <= high)
    inside = np.abs(x + size * heading) <= 1.0
    assert np.allclose(moved[inside], (x + size * heading)[inside])  # unbounced: a plain step
    assert np.array_equal(turned, np.where(inside, heading, -heading))
    clipped, kept = bounded_move(section, x, heading, size, low, high)  # the default: clip
    assert np.array_equal(clipped, np.clip(x + size * heading, low, high))
    assert kept is heading


def test_with_reflect_the_walk_between_episodes_bounces_off_a_bound(section):
    reflect = section.model_copy(update={"at_bounds": "reflect"})
    at_bound = {"distance.gain": 20.0, "press.gain": 1.0}
    for seed in range(50):  # a seed whose first heading points past distance's upper bound
        rows = [_row(0, 11.0, at_bound)]
        free = next_values(section, _knobs(high=1e6), rows, seed=seed)
        if free["distance.gain"] > 20.0:
            bounced = next_values(reflect, _knobs(), rows, seed=seed)
            over = math.log(free["distance.gain"]) - math.log(20.0)
            assert math.log(bounced["distance.gain"]) == pytest.approx(math.log(20.0) - over)
            assert bounced["press.gain"] == pytest.approx(free["press.gain"])
            # a fall keeps the heading, turned back in distance: the next step goes down too
            rows.append(_row(1, 6.0, bounced))
            after = next_values(reflect, _knobs(), rows, seed=seed)
            assert after["distance.gain"] < bounced["distance.gain"]
            return
    pytest.fail("no seed of 50 drew a heading past distance's bound")


class ZeroReward(gym.RewardWrapper):
    def reward(self, reward):  # noqa: ANN001, ANN201 - gymnasium's signature
        return 0.0


def _run(spec, out, episodes, wrapper=None):
    run = ReorganiseSettings(spec=str(spec), protocol="paper", episodes=episodes, out=out,
                             seed=1000, max_frames=FRAMES)
    return Reorganisation(run, env_wrapper=wrapper).run()


@pytest.mark.slow(seconds=12)
def test_a_run_steps_between_episodes_resumes_and_reads_no_reward(tmp_path):
    spec = _section(tmp_path=tmp_path)
    whole = _run(spec, tmp_path / "whole", 3)
    checked = load_checked_spec(spec).spec
    knobs = Reorganisation(ReorganiseSettings(spec=str(spec), protocol="paper", episodes=3,
                                              out=tmp_path / "x")).group_knobs
    # episode 0 played the spec's own values, each later one the step after the rows before
    assert whole[0].values == {f"{u}.gain": checked.units[u].gain
                               for u in ("distance", "direction", "position", "press")}
    for i, row in enumerate(whole[1:], start=1):
        assert row.values == next_values(checked.reorganisation, knobs, whole[:i], seed=2)
    assert all(row.reorganisations == 0 and row.measured > 0 for row in whole)
    assert whole[0].values != whole[1].values != whole[2].values
    _run(spec, tmp_path / "parts", 2)
    assert _run(spec, tmp_path / "parts", 3) == whole
    zeroed = _run(spec, tmp_path / "zeroed", 3, wrapper=ZeroReward)
    assert [r.values for r in zeroed] == [r.values for r in whole]
    assert [r.intrinsic_error for r in zeroed] == [r.intrinsic_error for r in whole]
    assert sum(r.score for r in zeroed) == 0 < sum(r.score for r in whole)


def test_a_bad_walk_is_a_one_line_error(tmp_path):
    spec = _section(SECTION.replace("walk: episodes", "walk: sometimes"), tmp_path=tmp_path)
    message = one_line_error(pct_inprocess("validate", str(spec)))
    assert "reorganisation.walk" in message and "episodes" in message and "play" in message
