"""The Breakout perceiver on the real emulator, checked against the RAM oracle.

Runs come from ``breakout_runs.py`` (one recorded run per protocol, shared by
the tests). "Visible" frames are those where some pixel of the ball lies outside
the intact bricks; when the ball is inside a brick of its own colour it cannot
be seen by any pixel method, and the perceiver extrapolates.
"""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest
from breakout_runs import (  # noqa: F401 (fixtures)
    BALL_TOL, Record, fs1_run, fs4_keep_run, fs4_run, fs4_vx_step_run, oracle)
from pct_breakout.perception import BreakoutParams, BreakoutPerceiver

from pct_core.api import EnvInfo
from pct_perception.trajectory import crossing_horizontal

OBS_TYPES = ("rgb", "grayscale")
LANDING_Y = BreakoutParams().landing_y


def ball_ok(s: dict[str, float], rec: Record, i: int) -> bool:
    return (s["ball_present"] == 1.0 and abs(s["ball_x"] - rec.ball_x[i]) <= BALL_TOL
            and abs(s["ball_y"] - rec.ball_y[i]) <= BALL_TOL)


def accuracy_by_region(rec: Record, obs_type: str) -> dict[str, tuple[int, float]]:
    """Region -> (visible frames, fraction of them with the ball within tolerance)."""
    hits: dict[str, list[bool]] = {"above": [], "among": [], "below": []}
    for i, s in enumerate(rec.signals[obs_type]):
        if rec.visible[i] and rec.ball_y[i] < LANDING_Y:
            hits[rec.region(i)].append(ball_ok(s, rec, i))
    return {r: (len(h), float(np.mean(h)) if h else 0.0) for r, h in hits.items()}


@pytest.mark.parametrize("obs_type", OBS_TYPES)
def test_after_reset_and_launch(obs_type):
    import ale_py

    gym.register_envs(ale_py)
    env = gym.make("BreakoutNoFrameskip-v4", obs_type=obs_type)
    ale = env.unwrapped.ale
    obs, _ = env.reset(seed=1)
    perceiver = BreakoutPerceiver(BreakoutParams(), EnvInfo(
        "BreakoutNoFrameskip-v4", obs.shape, obs_type, 1, tuple(env.unwrapped.get_action_meanings())))
    perceiver.reset(obs)
    s = perceiver.perceive(obs)
    _, _, in_play, paddle_left = oracle(ale.getRAM())
    assert not in_play
    assert (s["ball_absent"], s["ball_present"], s["ball_descending"]) == (1.0, 0.0, 0.0)
    assert s["paddle_x"] == paddle_left + 7.5 and s["paddle_width"] == 16.0
    assert s["bricks_remaining"] == 108.0

    obs, *_ = env.step(1)  # FIRE
    seen = 0
    for _ in range(40):
        s = perceiver.perceive(obs)
        bx, by, in_play, paddle_left = oracle(ale.getRAM())
        assert s["paddle_x"] == paddle_left + 7.5
        if in_play:
            assert s["ball_absent"] == 0.0
            assert abs(s["ball_x"] - bx) <= BALL_TOL and abs(s["ball_y"] - by) <= BALL_TOL
            seen += s["ball_present"] == 1.0
        obs, *_ = env.step(0)
    assert seen >= 38
    assert s["ball_descending"] == 1.0 and s["ball_vy"] > 0
    # Straight down from the serve: the prediction is the real landing point.
    c = crossing_horizontal(bx, by, s["ball_vx"], s["ball_vy"], LANDING_Y, 7.5, 151.5)
    assert c is not None and abs(s["landing_x"] - c.position) <= 1.0
    env.close()


@pytest.mark.parametrize("obs_type", OBS_TYPES)
def test_ball_found_below_among_and_above_the_bricks(fs1_run, obs_type):
    acc = accuracy_by_region(fs1_run, obs_type)
    for region, (n, frac) in acc.items():
        assert n >= 200, f"too few frames {region} the bricks: {n}"
        assert frac >= 0.99, f"{region}: {frac:.3f} of {n} visible frames within {BALL_TOL} px"


@pytest.mark.parametrize("obs_type", OBS_TYPES)
def test_ball_found_with_frameskip_4_and_sticky_actions(fs4_run, obs_type):
    acc = accuracy_by_region(fs4_run, obs_type)
    for region, (n, frac) in acc.items():
        assert n >= 30, f"too few frames {region} the bricks: {n}"
        assert frac >= 0.98, f"{region}: {frac:.3f} of {n} visible frames within {BALL_TOL} px"


@pytest.mark.parametrize("run", ["fs1_run", "fs4_run"])
def test_no_launch_requested_while_the_ball_is_in_play(run, request):
    rec: Record = request.getfixturevalue(run)
    for obs_type in OBS_TYPES:
        spurious = [i for i, s in enumerate(rec.signals[obs_type])
                    if s["ball_absent"] == 1.0 and rec.in_play[i] and rec.ball_y[i] < 180]
        assert spurious == []


def test_paddle_position_and_width(fs1_run, fs4_run):
    for rec in (fs1_run, fs4_run):
        for obs_type in OBS_TYPES:
            sig = rec.signals[obs_type]
            lefts = [s["paddle_x"] - (s["paddle_width"] - 1) / 2 for s in sig]
            assert np.array_equal(lefts, rec.paddle_left)
    widths = [s["paddle_width"] for s in fs1_run.signals["rgb"]]
    assert widths[0] == 16.0 and widths.count(12.0) >= 100  # shrinks after the top wall


def test_bricks_remaining_follows_the_score(fs1_run):
    hits = np.cumsum([r > 0 for r in fs1_run.reward])
    remaining = np.array([s["bricks_remaining"] for s in fs1_run.signals["grayscale"]])
    assert hits[-1] >= 30
    assert np.mean(remaining == 108 - hits) >= 0.99
    assert remaining[-1] == 108 - hits[-1]


def landing_events(rec: Record) -> list[tuple[float, float]]:
    """(fractional step, x) at which the oracle's ball reaches the paddle's row."""
    x, y, p = rec.ball_x, rec.ball_y, rec.in_play
    events = []
    for i in range(2, len(x)):
        if not (p[i] and p[i - 1] and p[i - 2]):
            continue
        vx, vy = x[i - 1] - x[i - 2], y[i - 1] - y[i - 2]
        if vy <= 0 or y[i - 1] >= LANDING_Y:
            continue
        # Reached the line, or bounced off the paddle within the step.
        if y[i] >= LANDING_Y or (y[i] <= y[i - 1] and y[i - 1] > 150):
            c = crossing_horizontal(x[i - 1], y[i - 1], vx, vy, LANDING_Y, 7.5, 151.5)
            assert c is not None
            events.append((i - 1 + c.steps, c.position))
    return events


def landing_errors(rec: Record, obs_type: str) -> dict[str, np.ndarray]:
    """Prediction errors (px) against the next observed landing, by the ball's situation."""
    events = landing_events(rec)
    errors: dict[str, list[float]] = {"descending": [], "ascending": [], "steps": []}
    j = 0
    for i, s in enumerate(rec.signals[obs_type]):
        while j < len(events) and events[j][0] < i:
            j += 1
        if j == len(events) or s["ball_present"] != 1.0 or s["steps_to_landing"] < 2:
            continue
        if j > 0 and i <= events[j - 1][0] + 1:
            continue  # just bounced: the velocity is being measured
        t_event, x_event = events[j]
        if s["ball_descending"] and s["ball_y"] > 95:  # below the bricks: nothing in the way
            errors["descending"].append(abs(s["landing_x"] - x_event))
            errors["steps"].append(abs(s["steps_to_landing"] - (t_event - i)))
        elif not s["ball_descending"] and s["ball_y"] > 95:
            errors["ascending"].append(abs(s["landing_x"] - x_event))
    return {k: np.array(v) for k, v in errors.items()}


@pytest.mark.parametrize("run,descending_ok", [("fs1_run", 0.97), ("fs4_run", 0.9)])
def test_landing_prediction_matches_the_observed_landing(run, descending_ok, request):
    rec: Record = request.getfixturevalue(run)
    err = landing_errors(rec, "grayscale")
    assert len(err["descending"]) >= 100
    assert np.mean(err["descending"] <= 3.0) >= descending_ok
    assert np.mean(err["steps"] <= 2.0) >= descending_ok
    # Rising balls bounce off bricks first (and may speed up): a looser check.
    assert np.median(err["ascending"]) <= (4.0 if rec.frameskip == 1 else 10.0)


def one_step_jumps(rec: Record) -> int:
    """Steps whose landing_x is > 20 px from the step before, the steps on either side agreeing."""
    lx = [s["landing_x"] for s in rec.signals["grayscale"]]
    return sum(1 for a, b, c in zip(lx, lx[1:], lx[2:]) if abs(a - c) < 6 and abs(b - a) > 20)


def test_bounces_keep_speed_removes_one_step_jumps_of_the_landing_point(fs4_run, fs4_keep_run):
    """A bounce inside a step (the ball moved less than its speed, or not at all) reported as
    a slow or still ball makes the landing point jump for a step; keeping the speed does not."""
    plain, kept = one_step_jumps(fs4_run), one_step_jumps(fs4_keep_run)
    assert plain >= 10
    assert kept <= plain // 4
    err_plain = landing_errors(fs4_run, "grayscale")["descending"]
    err_kept = landing_errors(fs4_keep_run, "grayscale")["descending"]
    assert np.mean(err_kept <= 3.0) >= max(0.97, np.mean(err_plain <= 3.0))


def test_ball_vx_step_brings_the_descending_prediction_closer(fs4_keep_run, fs4_vx_step_run):
    """The game's horizontal speeds are multiples of 0.5 px/frame; the fit after a wall bounce
    is not (7.6 px/step for 8): rounded, the landing point lies nearer the observed landing."""
    kept = landing_errors(fs4_keep_run, "grayscale")["descending"]
    stepped = landing_errors(fs4_vx_step_run, "grayscale")["descending"]
    print(f"within 1 px {np.mean(kept <= 1.0):.3f} -> {np.mean(stepped <= 1.0):.3f}, "
          f"3 px {np.mean(kept <= 3.0):.3f} -> {np.mean(stepped <= 3.0):.3f}, "
          f"mean {kept.mean():.2f} -> {stepped.mean():.2f} px ({len(kept)}, {len(stepped)})")
    assert np.mean(stepped <= 3.0) >= np.mean(kept <= 3.0)
    assert stepped.mean() < kept.mean()


def test_ball_absent_after_a_miss():
    """No paddle movement: the ball is lost; ball_absent must rise soon after it leaves."""
    import ale_py

    gym.register_envs(ale_py)
    env = gym.make("BreakoutNoFrameskip-v4", obs_type="grayscale")
    ale = env.unwrapped.ale
    obs, _ = env.reset(seed=2)
    perceiver = BreakoutPerceiver(BreakoutParams(), EnvInfo(
        "BreakoutNoFrameskip-v4", obs.shape, "grayscale", 1, tuple(env.unwrapped.get_action_meanings())))
    perceiver.reset(obs)
    obs, *_ = env.step(1)
    lives, left_at, absent_at, in_play_seen = ale.lives(), None, None, False
    for t in range(400):
        s = perceiver.perceive(obs)
        _, by, in_play, _ = oracle(ale.getRAM())
        in_play_seen |= in_play
        if in_play_seen and not in_play and left_at is None:
            left_at = t
        if left_at is not None and s["ball_absent"] == 1.0:
            absent_at = t
            break
        if in_play and by < LANDING_Y:  # past the paddle it counts as gone
            assert s["ball_absent"] == 0.0
        obs, *_ = env.step(0)
    assert left_at is not None and absent_at is not None
    assert absent_at - left_at <= BreakoutParams().lost_after_frames
    for _ in range(100):  # the life is lost a little later; the ball stays absent
        obs, *_ = env.step(0)
        assert perceiver.perceive(obs)["ball_absent"] == 1.0
    assert ale.lives() == lives - 1
    env.close()
