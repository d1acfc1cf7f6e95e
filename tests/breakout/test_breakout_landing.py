"""The brick-aware landing prediction (pct_breakout.landing.march), hand-made walls."""

import pytest
from pct_breakout.landing import BrickField, march

from pct_perception.trajectory import crossing_horizontal

# Two brick rows of four 10-px bricks over x 0..40; rows span y 20..30 and 30..40.
FIELD = BrickField(x_min=0.0, x_max=40.0, y_min=0.0, landing_y=100.0,
                   row_top_lines=(20.0, 30.0), row_bottom_lines=(30.0, 40.0),
                   left=0.0, brick_width=10.0, columns=4)
FULL = [[True] * 4, [True] * 4]
EMPTY = [[False] * 4, [False] * 4]


def test_descending_below_the_bricks_is_a_straight_crossing():
    assert march(5.0, 60.0, 0.5, 2.0, FULL, FIELD) == (15.0, 20.0)


def test_no_bricks_means_the_top_wall():
    got = march(5.0, 60.0, 0.5, -2.0, EMPTY, FIELD)
    want = crossing_horizontal(5.0, 60.0, 0.5, -2.0, 100.0, 0.0, 40.0, far_wall_y=0.0)
    assert want is not None and got == pytest.approx((want.position, want.steps))


def test_bounce_off_the_lowest_row():
    # Up 20 px to y=40 (10 steps, x 5 -> 10: column 1, intact), then down 60 px (30 steps).
    assert march(5.0, 60.0, 0.5, -2.0, FULL, FIELD) == pytest.approx((25.0, 40.0))


def test_through_a_hole_to_the_row_above():
    cells = [[True] * 4, [True, False, True, True]]  # column 1 of the lower row is gone
    # Crosses y=40 at x=10 (column 1: a hole), reaches y=30 at x=12.5, column 1 of row 0.
    x, steps = march(5.0, 60.0, 0.5, -2.0, cells, FIELD)
    assert steps == pytest.approx(15 + 35)
    assert x == pytest.approx(12.5 + 0.5 * 35)


def test_from_above_a_hit_brick_is_gone_on_the_way_back():
    # Above the wall at y=10, falling straight onto row 0 column 2: bounces up to the
    # top wall, falls again through the gap the hit made, and through row 1 (a hole).
    cells = [[True] * 4, [True, True, False, True]]
    x, steps = march(25.0, 10.0, 0.0, 2.0, cells, FIELD)
    assert x == 25.0
    assert steps == pytest.approx((20 - 10) / 2 + 20 / 2 + 100 / 2)


def test_side_walls_reflect_inside_the_wall_area():
    x, steps = march(38.0, 60.0, 1.0, 2.0, FULL, FIELD)
    assert (x, steps) == pytest.approx((22.0, 20.0))  # free 58 -> 40 - 18


def test_no_vertical_motion_or_too_many_bounces():
    assert march(5.0, 60.0, 1.0, 0.0, FULL, FIELD) is None
    # Trapped above a full wall, bouncing between it and the top wall: gives up.
    assert march(5.0, 10.0, 0.0, 2.0, FULL, FIELD, max_bounces=0) is None
