"""What the perceiver offers the aim (paths, the final descent) and the aim units of the YAML."""

import numpy as np
import pytest
from pathlib import Path

from pct_breakout.landing import BrickField, march, path_hits
from pct_breakout.perception import BreakoutParams, BreakoutPerceiver

from pct_core.api import EnvInfo
from pct_core.binding.check import check_spec
from pct_core.control.hierarchy import Hierarchy
from pct_core.play.agent import lookaheads_of
from pct_core.plugins.registry import load_plugins
from pct_core.spec.load import load_spec

HIERARCHIES = Path(__file__).resolve().parents[2] / "hierarchies"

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


def test_the_perceiver_reports_what_each_side_would_hit_as_the_final_descent_starts():
    """left/right_path_bricks: the outgoing paths from the landing point, predicted once."""
    perceiver = _perceiver(1, brick_rows=6)
    frame = np.zeros((210, 160), np.uint8)
    frame[189:193, 72:88] = 200  # the paddle
    frame[57 + 5 * 6:57 + 6 * 6, 8:16] = 180  # one brick, bottom row, far left column
    perceiver.reset(frame)
    seen = []
    for y in range(100, 184, 3):
        f = frame.copy()
        f[y:y + 4, 30:32] = 200  # the ball falling straight down at x 30.5
        s = perceiver.perceive(f)
        seen.append((s["final_descent"], s["left_path_bricks"], s["right_path_bricks"]))
    assert seen[0][0] == 0.0  # no velocity yet
    assert all(d == 1.0 for d, _, _ in seen[2:])
    # Straight down the speed is (0, 3): both outgoing paths go straight up under x 30.5, not
    # under the brick at x 8-15; the counts are those of path_hits for that speed.
    cells = perceiver._cells_list
    field = perceiver._field
    _, left, right = seen[-1]
    assert left == path_hits(30.5, field.landing_y, -0.0, -3.0, cells, field, 12, 2.0) == 0
    assert right == 0


def _perceiver(frameskip: int, **params) -> BreakoutPerceiver:
    return BreakoutPerceiver(BreakoutParams(**params),
                             EnvInfo("BreakoutNoFrameskip-v4", (210, 160), "grayscale", frameskip,
                                     ("NOOP", "FIRE", "RIGHT", "LEFT")))


def _aim_units(name: str) -> Hierarchy:
    return Hierarchy(check_spec(load_spec(HIERARCHIES / name), load_plugins()))


@pytest.mark.parametrize("name, frameskip", [("breakout.yaml", 1), ("breakout-v5.yaml", 4)])
def test_the_aim_units_break_a_loop_after_1500_frames_and_let_go_after_4000(name, frameskip):
    """A ball that falls forever without a brick: offset 0, then +-3 (aim), then 30 (let go)."""
    h = _aim_units(name)
    h.reset(0)
    checked = check_spec(load_spec(HIERARCHIES / name), load_plugins())
    params = checked.params  # the spec's own
    perceiver = _perceiver(frameskip, **{**params.model_dump(), "brick_rows": 0})
    looks = lookaheads_of(checked)  # breakout-v5's catch, as the agent runs it
    frame = np.zeros((210, 160), np.uint8)
    frame[189:193, 72:88] = 200  # the paddle
    perceiver.reset(frame)
    offsets = []
    y, vy = 100.0, 4.0
    for _ in range(6000 // frameskip):
        f = frame.copy()
        top = int(y)
        f[top:top + 4, 60:62] = 200  # the ball, bouncing between y 100 and the paddle
        s = perceiver.perceive(f)
        for look in looks:
            s.update(zip(look.signal_names, look.values(perceiver.model_state(look.state))))
        h.step({**s, "press_rate": 0.0})
        aim = h.units["aim"].output
        offsets.append((s["steps_since_brick"] * frameskip, aim, s["final_descent"]))
        distance = h.units["distance"]
        assert distance.reference == pytest.approx(s["landing_x"] - aim)  # the target
        y += vy
        if y >= 184 or y <= 100:
            vy = -vy
    assert all(o == 0 for f, o, d in offsets if f < 1500 or not d)
    aiming = {o for f, o, d in offsets if 1500 <= f < 4000 and d}
    assert aiming == {3.0, -3.0}  # no brick: the schedule alternates the sides
    first = [o for f, o, d in offsets if 1500 <= f < 2100 and d]
    assert set(first) == {3.0} or set(first) == {3.0, 0.0}  # the schedule starts on the right
    # The ball lands left of the centre (x 60.5): let it go with the paddle to its right.
    assert {o for f, o, d in offsets if f >= 4000 + 200 and d} == {-30.0}


def test_the_side_whose_path_hits_more_bricks_overrules_the_schedule():
    """prefer/side: more bricks on one side's path win, whatever the schedule says."""
    h = _aim_units("breakout.yaml")
    h.reset(0)
    signals = {name: 0.0 for name in load_plugins().providers["breakout"].signals}
    base = {**signals, "press_rate": 0.0, "landing_x": 80.0, "steps_since_brick": 2200.0}
    got = []
    for left, right in ((0.0, 0.0), (2.0, 1.0), (1.0, 2.0)):
        h.reset(0)
        h.step({**base, "final_descent": 0.0})
        h.step({**base, "final_descent": 1.0, "left_path_bricks": left,
                "right_path_bricks": right})
        got.append(h.units["aim"].output)
    assert got == [-3.0, -3.0, 3.0]  # 2200 frames: the schedule's second half (left)


def test_march_records_the_path_for_drawing():
    points: list = []
    end = march(40.0, 150.0, -3.0, -3.0, EMPTY, FIELD, points=points)
    assert end is not None
    xs = [p[0] for p in points]
    assert FIELD.x_min in xs  # the left wall bounce
    assert points[-1] == pytest.approx((end[0], FIELD.landing_y))
    assert any(p[1] == FIELD.y_min for p in points)  # the top wall bounce


