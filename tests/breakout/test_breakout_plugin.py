"""The Breakout plugin: registration through pluggy, parameters, the signal contract."""

import math

import numpy as np
import pytest
from pct_breakout import plugin
from pct_breakout.perception import SIGNALS, BreakoutParams, BreakoutPerceiver
from pydantic import ValidationError

from pct_core.api import EnvInfo, Perceiver, PerceptionProvider
from pct_core.plugins.registry import providers_of

ENV = EnvInfo("BreakoutNoFrameskip-v4", (210, 160, 3), "rgb", 1, ("NOOP", "FIRE", "RIGHT", "LEFT"))


def registered() -> tuple[PerceptionProvider, ...]:
    return providers_of(plugin, "breakout")


def test_the_hook_registers_the_breakout_provider():
    (provider,) = registered()
    assert provider.name == "breakout"
    assert provider.params_model is BreakoutParams
    assert (provider.launch_action, provider.launch_signal) == ("FIRE", "ball_absent")
    required = {"paddle_x", "paddle_vx", "paddle_width", "ball_x", "ball_y", "ball_vx", "ball_vy",
                "ball_present", "ball_absent", "landing_x", "steps_to_landing", "ball_descending"}
    assert required <= set(provider.signals)
    assert provider.launch_signal in provider.signals
    assert all(isinstance(d, str) and d for d in provider.signals.values())


def test_params_have_game_defaults_and_reject_unknown_or_inconsistent_ones():
    p = BreakoutParams()
    assert (p.field_left, p.field_right, p.bricks_top, p.paddle_top) == (8, 152, 57, 189)
    assert BreakoutParams.model_validate({"ascending": "top_wall"}).ascending == "top_wall"
    with pytest.raises(ValidationError):
        BreakoutParams.model_validate({"no_such": 1})
    with pytest.raises(ValidationError):
        BreakoutParams(field_right=150)  # not a whole number of bricks
    with pytest.raises(ValidationError):
        BreakoutParams(ascending="guess")  # type: ignore[arg-type]


@pytest.mark.parametrize("shape", [(210, 160, 3), (210, 160)])
def test_every_declared_signal_is_a_finite_float(shape):
    (provider,) = registered()
    perceiver = provider.factory(BreakoutParams(), ENV)
    assert isinstance(perceiver, Perceiver)
    frame = np.zeros(shape, np.uint8)
    perceiver.reset(frame)
    for _ in range(3):  # a black frame: nothing to see, still all signals
        signals = perceiver.perceive(frame)
        assert list(signals) == list(SIGNALS)
        assert all(isinstance(v, float) and math.isfinite(v) for v in signals.values())
    assert signals["ball_absent"] == 1.0 and signals["ball_present"] == 0.0


def test_rejects_frames_of_another_game():
    with pytest.raises(ValueError):
        BreakoutPerceiver(BreakoutParams(), EnvInfo("x", (250, 160, 3), "rgb", 1, ()))


def test_annotations_describe_paddle_ball_path_and_landing():
    from pct_core.api import AnnotatingPerceiver, Box, Line, Point

    perceiver = BreakoutPerceiver(BreakoutParams(brick_rows=0), ENV)
    assert isinstance(perceiver, AnnotatingPerceiver)
    frame = np.zeros((210, 160, 3), np.uint8)
    frame[189:193, 72:88] = 200  # the paddle, x 72-87
    perceiver.reset(frame)
    assert [s.label for s in perceiver.annotations()] == ["paddle"]  # no ball yet
    for y in (120, 124, 128):  # a ball falling to the right
        f = frame.copy()
        f[y:y + 4, 60 + (y - 120) // 2:62 + (y - 120) // 2] = 200
        signals = perceiver.perceive(f)
    shapes = perceiver.annotations()
    labels = [s.label for s in shapes]
    assert labels[:2] == ["paddle", "ball"] and "landing" in labels and "path" in labels
    paddle, ball = shapes[0], shapes[1]
    assert isinstance(paddle, Box) and (paddle.x, paddle.w) == (72, 16)
    assert isinstance(ball, Box) and (ball.w, ball.h) == (2, 4)
    landing = next(s for s in shapes if s.label == "landing")
    assert isinstance(landing, Point) and landing.x == signals["landing_x"]
    path = [s for s in shapes if isinstance(s, Line)]
    assert path[-1].y1 == BreakoutParams().landing_y  # the path ends at the paddle's row


def test_ball_vx_step_rounds_the_measured_horizontal_speed_and_defaults_off():
    def play(params):
        perceiver = BreakoutPerceiver(params, ENV)
        frame = np.zeros((210, 160, 3), np.uint8)
        frame[189:193, 72:88] = 200  # the paddle
        perceiver.reset(frame)
        x = 60
        for y, dx in zip((120, 124, 128, 132, 136), (2, 2, 3, 2, 0)):  # falling to the right
            f = frame.copy()
            f[y:y + 4, x:x + 2] = 200
            signals = perceiver.perceive(f)
            x += dx
        return signals

    measured = play(BreakoutParams(brick_rows=0))
    rounded = play(BreakoutParams(brick_rows=0, ball_vx_step=0.5))
    assert BreakoutParams().ball_vx_step == 0.0
    assert measured["ball_vx"] % 0.5 != 0  # the fit of 2, 2, 3, 2 px
    assert rounded["ball_vx"] % 0.5 == 0 and abs(rounded["ball_vx"] - measured["ball_vx"]) <= 0.25
    assert rounded["landing_x"] != measured["landing_x"]
