"""The Pong plugin: registration through pluggy, parameters, the signal contract, the shots."""

import math
from pathlib import Path

import numpy as np
import pytest
from pct_pong import plugin
from pct_pong.perception import SIGNALS, PongParams, PongPerceiver, key_bytes
from pct_pong.strategy import INFEASIBLE, OpponentModel, Shot, ShotTable, opponent_margin
from pydantic import ValidationError

from pct_core.api import EnvInfo, Perceiver, PerceptionProvider
from pct_core.plugins.registry import providers_of

MEANINGS = ("NOOP", "FIRE", "RIGHT", "LEFT", "RIGHTFIRE", "LEFTFIRE")
GRAY = EnvInfo("PongNoFrameskip-v4", (210, 160), "grayscale", 1, MEANINGS)
RGB = EnvInfo("PongNoFrameskip-v4", (210, 160, 3), "rgb", 1, MEANINGS)


def registered() -> tuple[PerceptionProvider, ...]:
    return providers_of(plugin, "pong")


def test_the_hook_registers_the_pong_provider():
    (provider,) = registered()
    assert provider.name == "pong"
    assert provider.params_model is PongParams
    assert provider.launch_action == "FIRE"
    assert provider.launch_signal in provider.signals
    required = {"paddle_y", "paddle_vy", "ball_x", "ball_y", "ball_vx", "ball_vy", "ball_present",
                "ball_absent", "crossing_y", "steps_to_crossing", "opponent_y", "ball_approaching",
                "shot_margin_0", "shot_margin_1", "shot_margin_2", "rally_hits", "our_score",
                "opponent_score"}
    assert required <= set(provider.signals)
    assert all(isinstance(d, str) and d for d in provider.signals.values())


def test_params_have_game_defaults_and_reject_unknown_or_inconsistent_ones():
    p = PongParams()
    assert (p.field_top, p.field_bottom, p.paddle_height, p.contact_x) == (34, 194, 16, 139.0)
    assert p.paddle_colour == (92, 186, 92) and p.opponent_colour == (213, 130, 74)
    assert [s.name for s in p.shots][0] == "middle"
    with pytest.raises(ValidationError):
        PongParams.model_validate({"no_such": 1})
    with pytest.raises(ValidationError):
        PongParams(field_top=100, field_bottom=50)
    with pytest.raises(ValidationError):
        PongParams(contact_x=10.0)  # our paddle is on the right
    with pytest.raises(ValidationError):
        PongParams.model_validate({"shots": []})
    with pytest.raises(ValidationError, match="must end above field_top"):
        PongParams(digit_block=8)  # 5 squares of 8 px reach into the field
    with pytest.raises(ValidationError, match="does not fit"):
        PongParams(our_digits_x=(100, 150))
    with pytest.raises(ValidationError, match="min_margin is no longer a perception parameter"):
        PongParams.model_validate({"min_margin": 4})  # the shot choice is in the hierarchy now


def test_key_bytes_tell_the_colours_apart_in_both_observation_types():
    p = PongParams()
    others = [p.opponent_colour, p.ball_colour, p.background_colour]
    assert key_bytes(p.paddle_colour, others, "grayscale") == (0, 147)
    for colour in (p.paddle_colour, p.opponent_colour, p.ball_colour):
        rest = [c for c in others + [p.paddle_colour] if c != colour]
        channel, value = key_bytes(colour, rest, "rgb")
        assert value == colour[channel] and all(value not in c for c in rest)
    with pytest.raises(ValueError):
        key_bytes((1, 2, 3), [(1, 2, 3)], "rgb")


@pytest.mark.parametrize("env", [GRAY, RGB], ids=["grayscale", "rgb"])
def test_every_signal_is_a_finite_float_even_on_an_empty_frame(env):
    perceiver = PongPerceiver(PongParams(), env)
    assert isinstance(perceiver, Perceiver)
    frame = np.zeros(env.obs_shape, dtype=np.uint8)
    perceiver.reset(frame)
    for _ in range(3):
        signals = perceiver.perceive(frame)
        assert set(signals) == set(SIGNALS)
        assert all(isinstance(v, float) and math.isfinite(v) for v in signals.values())
    assert signals["ball_absent"] == 1.0 and signals["ball_present"] == 0.0


def test_a_frame_of_the_wrong_kind_is_refused():
    perceiver = PongPerceiver(PongParams(), GRAY)
    with pytest.raises(ValueError):
        perceiver.perceive(np.zeros((210, 160, 3), dtype=np.uint8))


def draw(gray: bool, paddle_top: int, opponent_top: int, ball: tuple[int, int] | None) -> np.ndarray:
    """A synthetic Pong frame: paddles and ball at the given rows (ball: left x, top y)."""
    p = PongParams()
    frame = np.empty((210, 160, 3), dtype=np.uint8)
    frame[:] = p.background_colour
    frame[24:34] = frame[194:] = p.ball_colour  # the white borders
    for top, colour, x in ((paddle_top, p.paddle_colour, 140), (opponent_top, p.opponent_colour, 16)):
        rows = slice(max(34, top), min(194, top + 16))
        frame[rows, x:x + 4] = colour
    if ball is not None:
        bx, by = ball
        frame[max(34, by):min(194, by + 4), bx:bx + 2] = p.ball_colour
    if not gray:
        return frame
    weights = np.array([0.299, 0.587, 0.114])
    return np.round(frame @ weights).astype(np.uint8)


@pytest.mark.parametrize("gray", [True, False], ids=["grayscale", "rgb"])
def test_synthetic_frames_give_positions_velocities_and_a_crossing(gray):
    perceiver = PongPerceiver(PongParams(), GRAY if gray else RGB)
    perceiver.reset(draw(gray, 100, 60, None))
    signals = None
    for k in range(12):  # ball moving right and down, 1 px/frame each way
        signals = perceiver.perceive(draw(gray, 100, 60, (60 + k, 90 + k)))
    assert signals["paddle_y"] == 107.5 and signals["opponent_y"] == 67.5
    assert signals["ball_x"] == pytest.approx(71.5) and signals["ball_y"] == pytest.approx(102.5)
    assert signals["ball_vx"] == pytest.approx(1.0) and signals["ball_vy"] == pytest.approx(1.0)
    assert signals["steps_to_crossing"] == pytest.approx(139 - 71)
    assert signals["crossing_y"] == pytest.approx(101 + 68 + 1.5)
    assert signals["ball_present"] == 1.0 and signals["ball_absent"] == 0.0


def test_a_paddle_behind_the_top_border_is_placed_from_its_visible_bottom():
    perceiver = PongPerceiver(PongParams(), GRAY)
    signals = perceiver.perceive(draw(True, 25, 60, None))  # rows 25..40, visible 34..40
    assert signals["paddle_y"] == 25 + 7.5


def test_the_opponent_misses_fast_shots_that_do_not_bounce_near_it():
    model = OpponentModel(speed=1.75, aim=-1.0, paddle_height=16, ball_height=4,
                          wall_top=31.0, wall_bottom=192.0, frames=119)
    assert opponent_margin(100.0, 0.0, model) < 0  # a straight ball is always returned
    assert opponent_margin(100.0, 1.0, model) < 0  # so is a slow one
    assert opponent_margin(60.0, 2.0, model) > 0  # steep down from high up: it cannot keep up
    shots = [Shot("middle", 6.0, 0.0), Shot("top_edge", 0.0, -2.0), Shot("bottom_edge", 12.0, 2.0)]
    table = ShotTable(shots, model, 31, 192, paddle_top_range=(24.0, 190.0))
    high = table.row_margins(60.0)
    assert high[2] >= 1.0 and high[2] > max(high[:2])  # steep down from high up beats it
    assert max(table.row_margins(188.0)) < 1.0  # nothing beats it from the bottom corner
    assert table.margin(30.0, 2) == INFEASIBLE  # the paddle top would be 18: out of reach
    assert table.margin(60.4, 2) == high[2]  # rows are rounded


def test_the_opponents_reach_past_its_column_can_only_lower_a_margin():
    base = dict(speed=1.75, aim=-1.0, paddle_height=16, ball_height=4, wall_top=31.0,
                wall_bottom=192.0, frames=119)
    at_column, reaching = OpponentModel(**base), OpponentModel(**base, reach_frames=4)
    rows = range(31, 193)
    for vy in (-2.0, -1.0, 0.0, 1.0, 2.0):
        for row in rows:
            assert opponent_margin(float(row), vy, reaching) <= opponent_margin(
                float(row), vy, at_column)
    # a steep shot down from row 117 bounces off both walls and meets the opponent's paddle
    # coming up just past its column (the game returns it): won at the column, lost with reach
    assert opponent_margin(117.0, 2.0, at_column) > 0 >= opponent_margin(117.0, 2.0, reaching)
    assert OpponentModel(**base).reach_frames == 0  # off unless asked for
    default = PongPerceiver(PongParams(), GRAY).table.margins
    assert PongPerceiver(PongParams(opponent_reach_frames=0), GRAY).table.margins == default
    assert PongPerceiver(PongParams(opponent_reach_frames=4), GRAY).table.margins != default
    with pytest.raises(ValueError):
        PongParams(opponent_reach_frames=-1)


def test_the_shot_units_choose_the_best_margin_keep_it_near_contact_and_vary_the_safe_shot():
    """pong.yaml's shot level: lock, shot, variation, offset, contact."""
    from pct_core.control.hierarchy import Hierarchy
    from pct_core.plugins.registry import load_plugins
    from pct_core.binding.check import check_spec
    from pct_core.spec.load import load_spec
    root = Path(__file__).resolve().parents[2]
    h = Hierarchy(check_spec(load_spec(root / "hierarchies" / "pong.yaml"), load_plugins()))
    h.reset(0)
    base = {name: 0.0 for name in SIGNALS} | {"press_rate": 0.0, "crossing_y": 61.5,
                                               "ball_approaching": 1.0}
    def step(**values):
        h.step(base | values)
        return h.units["shot"].output, h.units["contact"].output
    far = {"steps_to_crossing": 50.0}
    assert step(shot_margin_0=-5.0, shot_margin_1=-3.0, shot_margin_2=4.0, **far) == (2.0, 48.0)
    # Still beating the opponent (>= 1 px): kept, though another shot now looks better.
    assert step(shot_margin_0=-5.0, shot_margin_1=9.0, shot_margin_2=1.0, **far)[0] == 2.0
    # No longer: the best one.
    assert step(shot_margin_0=-5.0, shot_margin_1=9.0, shot_margin_2=0.0, **far)[0] == 1.0
    # Within 6 steps of contact the shot is kept whatever the prediction says.
    assert step(shot_margin_0=-5.0, shot_margin_1=-9.0, shot_margin_2=7.0,
                steps_to_crossing=5.0)[0] == 1.0
    # Moving away: the safe shot, its offset 6 varied by 0, +3, -3 over the rally's returns.
    got = [step(ball_approaching=0.0, rally_hits=float(n)) for n in range(4)]
    assert got == [(0.0, 54.0), (0.0, 51.0), (0.0, 57.0), (0.0, 54.0)]
    assert step(ball_approaching=0.0, crossing_y=20.0)[1] == 24.0  # within the paddle's reach
