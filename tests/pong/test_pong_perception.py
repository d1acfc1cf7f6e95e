"""Pong perception on real frames, against the RAM as an independent oracle.

Tolerances: the ALE draws Pong's paddles and ball one row off the RAM half of
the time, so positions agree within 1 px; the crossing prediction (with wall
reflections) within 2 px of where the ball really crosses our paddle's column.
"""

from __future__ import annotations

import numpy as np
import pytest
from pong_support import Record

FIELD_TOP, FIELD_BOTTOM = 34, 194


def test_rgb_and_grayscale_frames_give_the_same_signals(fs1_run: Record, fs4_run: Record):
    for run in (fs1_run, fs4_run):
        assert run.signals["rgb"] == run.signals["grayscale"]


@pytest.mark.parametrize("which", ["fs1_run", "fs4_run"])
def test_paddles_are_where_the_ram_says(which, request):
    run: Record = request.getfixturevalue(which)
    sig = run.signals["grayscale"]
    # (The paddle is drawn from the second frame of an episode on.)
    ours = np.array([s["paddle_y"] - 7.5 - t for s, t in zip(sig[2:], run.paddle_top[2:])])
    assert np.all(np.abs(ours) <= 1.0), np.unique(ours)
    # The opponent hides behind the top border between points; check it while it is visible.
    visible = [i for i, t in enumerate(run.opponent_top) if FIELD_TOP <= t <= FIELD_BOTTOM - 16]
    assert len(visible) > 0.9 * len(sig)
    theirs = np.array([sig[i]["opponent_y"] - 7.5 - run.opponent_top[i] for i in visible])
    assert np.mean(np.abs(theirs) <= 1.0) > 0.99


@pytest.mark.parametrize("which", ["fs1_run", "fs4_run"])
def test_ball_is_where_the_ram_says(which, request):
    run: Record = request.getfixturevalue(which)
    sig = run.signals["grayscale"]
    visible = [i for i in range(len(sig))
               if run.in_play(i) and FIELD_TOP <= run.ball_top[i] <= FIELD_BOTTOM - 4]
    assert len(visible) > 0.8 * len(sig)
    assert all(sig[i]["ball_present"] == 1.0 for i in visible)
    dx = np.array([sig[i]["ball_x"] - 0.5 - run.ball_x[i] for i in visible])
    dy = np.array([sig[i]["ball_y"] - 1.5 - run.ball_top[i] for i in visible])
    assert np.mean(np.abs(dx) <= 1.0) > 0.98  # the model's, off only right after a hit
    assert np.mean(np.abs(dy) <= 1.5) > 0.98
    assert np.max(np.abs(dy)) <= 4.0


@pytest.mark.parametrize("which", ["fs1_run", "fs4_run"])
def test_velocities_are_the_games_speeds(which, request):
    run: Record = request.getfixturevalue(which)
    fs = run.frameskip
    sig = run.signals["grayscale"]
    moving = [s for i, s in enumerate(sig) if i > 10 and run.in_play(i) and run.in_play(i - 10)]
    vx = np.array([abs(s["ball_vx"]) for s in moving]) / fs
    assert np.mean(np.abs(vx - 1.0) < 0.05) > 0.95
    vy = np.array([s["ball_vy"] for s in moving]) / fs
    assert set(np.unique(np.abs(vy))) <= {0.0, 1.0, 2.0, 3.0}
    assert len(set(np.unique(vy))) >= 4  # the cheat policy makes every kind of shot


def crossing_errors(run: Record, near: float, far: float) -> np.ndarray:
    """Predicted minus actual ball top where the ball reaches our paddle's column (x = 139).

    For every step with the ball moving towards us between x = ``near`` and
    ``far`` px from that column, the step at which the ball (per the RAM)
    reaches x = 139 before turning back gives the actual crossing.
    """
    sig = run.signals["grayscale"]
    return np.array([sig[i]["crossing_y"] - 1.5 - run.ball_top[j]
                     for i, j in crossings(run, near, far)])


def crossings(run: Record, near: float, far: float) -> list[tuple[int, int]]:
    """(step, step of the crossing) for every step with the ball moving towards our paddle's
    column (x = 139) ``near``-``far`` px from it and the step at which it reaches x = 139 (per
    the RAM) before turning back; a ball that passed it between two frame-skipped steps, or a
    point that ended, gives none."""
    out = []
    for i in range(1, len(run.signals["grayscale"])):
        if not (run.in_play(i) and run.in_play(i - 1) and run.ball_x[i] > run.ball_x[i - 1]):
            continue
        if not near <= 139 - run.ball_x[i] <= far:
            continue
        j = i
        while (j + 1 < len(run.signals["grayscale"]) and run.in_play(j + 1)
               and run.ball_x[j] < 139 and run.ball_x[j + 1] > run.ball_x[j]):
            j += 1
        if run.ball_x[j] == 139:
            out.append((i, j))
    return out


@pytest.mark.parametrize("which", ["fs1_run", "fs4_run"])
def test_crossing_prediction_matches_the_observed_crossing(which, request):
    run: Record = request.getfixturevalue(which)
    far = crossing_errors(run, 60, 110)  # one or two wall bounces ahead
    near = crossing_errors(run, 0, 59)
    assert len(far) > 20 and len(near) > 20
    assert np.mean(np.abs(far) <= 2.0) > 0.95
    assert np.mean(np.abs(near) <= 2.0) > 0.98


def crossing_velocities(run: Record, near: float, far: float
                        ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(predicted, actual, then) vertical velocity of the ball, px per frame, where it reaches our
    paddle's column (x = 139), for the steps with the ball moving towards us ``near``-``far``
    px from that column. The actual one is the RAM's ball top over the last step before the
    crossing, only where no wall bounce falls in that step (the two steps before it agree);
    ``then`` is the ball's velocity at the step of the prediction."""
    sig, fs = run.signals["grayscale"], run.frameskip
    predicted, actual, now = [], [], []
    for i, j in crossings(run, near, far):
        if j - i < 2:
            continue
        last, before = (run.ball_top[j] - run.ball_top[j - 1],
                        run.ball_top[j - 1] - run.ball_top[j - 2])
        if last != before:
            continue  # a wall bounce (or a row of drawing noise) near the crossing
        predicted.append(sig[i]["crossing_vy"] / fs)
        actual.append(last / fs)
        now.append(sig[i]["ball_vy"] / fs)
    return np.array(predicted), np.array(actual), np.array(now)


@pytest.mark.parametrize("which", ["fs1_run", "fs4_run"])
def test_crossing_velocity_is_the_balls_at_the_crossing(which, request):
    run: Record = request.getfixturevalue(which)
    predicted, actual, then = crossing_velocities(run, 30, 110)
    assert len(actual) > 20
    assert np.mean(np.sign(then) != np.sign(actual)) > 0.1  # a wall bounce on the way, often
    assert np.mean(np.abs(predicted - actual) <= 0.5) > 0.95
    sig = run.signals["grayscale"]
    away = [s["crossing_vy"] for i, s in enumerate(sig) if run.in_play(i) and s["ball_vx"] < 0]
    assert away and set(away) == {0.0}  # nothing is predicted for a ball moving away


def test_steps_to_crossing_counts_down(fs1_run: Record):
    sig = fs1_run.signals["grayscale"]
    pairs = [(a["steps_to_crossing"], b["steps_to_crossing"]) for a, b in zip(sig, sig[1:])
             if a["ball_vx"] > 0 and b["ball_vx"] > 0 and b["steps_to_crossing"] > 0]
    assert len(pairs) > 100
    assert np.mean([abs(a - b - 1.0) < 0.1 for a, b in pairs]) > 0.95


def test_ball_absent_between_points_only(fs1_run: Record):
    sig = fs1_run.signals["grayscale"]
    for i, s in enumerate(sig):
        if s["ball_absent"] == 1.0:
            assert not fs1_run.in_play(i) or not FIELD_TOP <= fs1_run.ball_top[i] <= 190
    assert any(s["ball_absent"] == 1.0 for s in sig[:50])  # before the first serve
    assert all(s["serve_needed"] == 0.0 for s in sig)  # Pong serves by itself


def _score_lag(perceived: list[float], counted: list[int]) -> int:
    """Steps by which each perceived score lags the game's counter (fails on a wrong value)."""
    lag = 0
    for i, value in enumerate(perceived):
        back = next((k for k in range(i + 1) if counted[i - k] == value), None)
        assert back is not None, (i, value, counted[max(0, i - 3):i + 1])
        lag = max(lag, back)
    return lag


@pytest.mark.parametrize("which", ["fs1_run", "fs4_run", "random_game"])
def test_scores_are_the_games_counters_as_the_screen_shows_them(which, request):
    run: Record = request.getfixturevalue(which)
    for kind in ("grayscale", "rgb"):
        sig = run.signals[kind]
        for name, counted in (("our_score", run.our_score),
                              ("opponent_score", run.opponent_score)):
            perceived = [s[name] for s in sig]
            # Every reading is the counter's value now or at most 8 frames earlier ...
            lag = _score_lag(perceived, counted)
            assert lag * run.frameskip <= 8, (which, kind, name, lag)
            # ... and every value the counter held (but a last one not yet drawn) is read.
            assert set(counted[:len(counted) - lag]) <= set(perceived), (which, kind, name)


def test_every_digit_and_two_digit_scores_are_read(random_game: Record):
    perceived = [s["opponent_score"] for s in random_game.signals["grayscale"]]
    assert set(range(21)) <= set(perceived)  # 0 .. 20 (the game ends as it counts 21)
    assert max(random_game.our_score) < 10 <= max(perceived)
    assert random_game.signals["rgb"] == random_game.signals["grayscale"]


def test_points_won_by_both_sides_are_read(fs1_run: Record, fs4_run: Record):
    for run in (fs1_run, fs4_run):
        sig = run.signals["grayscale"]
        assert sig[-1]["our_score"] >= 1 and sig[-1]["our_score"] == run.our_score[-1]
