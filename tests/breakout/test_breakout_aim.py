"""The contact offset and the loop breaker (pct_breakout.aim), and their signals."""

import numpy as np
import pytest
from pct_breakout.aim import DROP, choose_side, contact_offset, path_hits, schedule_side
from pct_breakout.landing import BrickField, march
from pct_breakout.perception import BreakoutParams, BreakoutPerceiver

from pct_core.api import EnvInfo

# The game's geometry (see BreakoutParams): 18 columns of 8 px from x 8, rows of 6 px from y 57.
FIELD = BrickField(x_min=7.5, x_max=151.5, y_min=33.5, landing_y=187.5,
                   row_top_lines=tuple(57 + 6 * r - 1.5 for r in range(6)),
                   row_bottom_lines=tuple(57 + 6 * (r + 1) + 1.5 for r in range(6)),
                   left=8, brick_width=8, columns=18)
EMPTY = [[False] * 18 for _ in range(6)]


def one_brick(row: int, col: int) -> list[list[bool]]:
    cells = [r[:] for r in EMPTY]
    cells[row][col] = True
    return cells


def test_schedule_centre_then_alternating_sides_then_drop():
    after, switch, drop = 1500, 600, 6000
    assert [schedule_side(f, after, switch, drop) for f in (0, 1499)] == [0, 0]
    assert [schedule_side(f, after, switch, drop) for f in (1500, 2099)] == [1, 1]
    assert [schedule_side(f, after, switch, drop) for f in (2100, 2699)] == [-1, -1]
    assert schedule_side(2700, after, switch, drop) == 1
    assert schedule_side(5999, after, switch, drop) in (1, -1)
    assert schedule_side(6000, after, switch, drop) == DROP
    assert schedule_side(10**6, after, switch, 0) in (1, -1)  # drop_after 0: never drop
    assert schedule_side(0, 0, switch, drop) == 1  # aim_after 0: always aim


def test_every_side_switch_period_is_visited():
    sides = {schedule_side(f, 1500, 600, 0) for f in range(1500, 4000, 50)}
    assert sides == {1, -1}


def test_contact_offset_per_side():
    assert contact_offset(0, 0.5, 3.0) == 0.5
    assert contact_offset(1, 0.5, 3.0) == 3.0
    assert contact_offset(-1, 0.5, 3.0) == -3.0
    # Letting the ball go: the paddle stays between the ball and the field's centre.
    assert contact_offset(DROP, 0.0, 3.0, 30.0, landing_x=120.0, field_centre=79.5) == 30.0
    assert contact_offset(DROP, 0.0, 3.0, 30.0, landing_x=20.0, field_centre=79.5) == -30.0


def test_path_hits_counts_the_bricks_hit_surely():
    # From x 40 at 2 px/step to the right (3.4 up), the ball passes under the bottom row at
    # columns 10 (its edge, 2 px in) and 16 (well inside) on its way to the top and back.
    x, vx, vy = 40.0, 2.0, -3.4
    assert path_hits(x, FIELD.landing_y, vx, vy, EMPTY, FIELD, 12) == 0
    assert path_hits(x, FIELD.landing_y, vx, vy, one_brick(5, 10), FIELD, 12) == 1
    assert path_hits(x, FIELD.landing_y, vx, vy, one_brick(5, 16), FIELD, 12) == 1
    # With +-2 px of doubt about the start, grazing column 10 no longer counts; column 16 does.
    assert path_hits(x, FIELD.landing_y, vx, vy, one_brick(5, 10), FIELD, 12, spread=2.0) == 0
    assert path_hits(x, FIELD.landing_y, vx, vy, one_brick(5, 16), FIELD, 12, spread=2.0) == 1
    row = [r[:] for r in EMPTY]
    row[5] = [True] * 18
    assert path_hits(x, FIELD.landing_y, vx, vy, row, FIELD, 12, spread=2.0) == 1


def test_choose_side_prefers_the_side_whose_path_hits_a_brick():
    x, sx, sy = 80.0, 2.0, 3.4
    # Going right from x 80 the ball rises under column 13 or so; going left under column 6.
    right_cells, left_cells = [], []
    for cells, side in ((right_cells, 1), (left_cells, -1)):
        hits: set = set()
        full = [[True] * 18 for _ in range(6)]
        march(x, FIELD.landing_y, side * sx, -sy, full, FIELD, hits=hits)
        (r, c), = hits
        cells.extend(one_brick(r, c))
    # With the loop breaker idle the bricks do not matter.
    assert choose_side(0, 1500, 600, x, sx, sy, left_cells, FIELD, 12) == 0
    # Aiming: the side that hits the only brick wins over the schedule (which says +1 first).
    assert choose_side(1500, 1500, 600, x, sx, sy, left_cells, FIELD, 12) == -1
    assert choose_side(2100, 1500, 600, x, sx, sy, right_cells, FIELD, 12) == 1
    # No brick anywhere: the schedule.
    assert choose_side(1500, 1500, 600, x, sx, sy, EMPTY, FIELD, 12) == 1
    assert choose_side(2100, 1500, 600, x, sx, sy, EMPTY, FIELD, 12) == -1
    # Past drop_after: let it go.
    assert choose_side(7000, 1500, 600, x, sx, sy, left_cells, FIELD, 12, drop_after=6000) == DROP


def test_march_records_the_path_for_drawing():
    points: list = []
    end = march(40.0, 150.0, -3.0, -3.0, EMPTY, FIELD, points=points)
    assert end is not None
    xs = [p[0] for p in points]
    assert FIELD.x_min in xs  # the left wall bounce
    assert points[-1] == pytest.approx((end[0], FIELD.landing_y))
    assert any(p[1] == FIELD.y_min for p in points)  # the top wall bounce


@pytest.mark.parametrize("frameskip", [1, 4])
def test_the_perceiver_engages_the_loop_breaker_after_aim_after_frames(frameskip):
    """A ball that falls forever without a brick: offset 0, then +-aim_offset, then the drop."""
    params = BreakoutParams(aim_after_frames=400, aim_switch_frames=200, drop_after_frames=1200,
                            brick_rows=0, aim_offset=3.0, drop_offset=30.0)
    perceiver = BreakoutPerceiver(params, EnvInfo("BreakoutNoFrameskip-v4", (210, 160), "grayscale",
                                                  frameskip, ("NOOP", "FIRE", "RIGHT", "LEFT")))
    frame = np.zeros((210, 160), np.uint8)
    frame[189:193, 72:88] = 200  # the paddle
    perceiver.reset(frame)
    offsets = []
    y, vy = 100.0, 4.0
    for _ in range(3000 // frameskip):
        f = frame.copy()
        top = int(y)
        f[top:top + 4, 60:62] = 200  # the ball, bouncing between y 100 and the paddle
        s = perceiver.perceive(f)
        offsets.append((s["steps_since_brick"] * frameskip, s["contact_offset"], s["ball_descending"]))
        assert s["target_x"] == pytest.approx(s["landing_x"] - s["contact_offset"])
        y += vy
        if y >= 184 or y <= 100:
            vy = -vy
    seen = {round(o) for f, o, d in offsets}
    assert {0, 3, -3, 30} <= seen or {0, 3, -3, -30} <= seen
    assert all(o == 0 for f, o, d in offsets if f < 400)
    assert all(abs(o) == 30 for f, o, d in offsets if f > 1200 + 100 and d)
