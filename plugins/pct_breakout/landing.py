"""Where will the ball reach the paddle's row? Following it through the brick wall.

The ball is a point (its centre) moving in straight lines at a constant
velocity. It reflects off the side walls (horizontal velocity flips), the top
wall and intact bricks (vertical velocity flips, as in the game: a brick hit
never changes the horizontal velocity). Bricks are cells of a grid; the ball
touches brick row ``r`` from above when its centre reaches
``row_top_lines[r]`` and from below at ``row_bottom_lines[r]``. A brick that
was hit on the way is gone for the rest of the path.

Only the moments the ball crosses a brick row's boundary are computed (the x
there is a closed-form fold between the side walls), so the cost is a few
operations per brick row crossed, not per pixel.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

__all__ = ["BrickField", "march", "path_hits"]


@dataclass(frozen=True, slots=True)
class BrickField:
    """The geometry the ball moves in, in ball-centre coordinates (pixels)."""

    x_min: float
    """Centre x where the ball bounces off the left wall."""
    x_max: float
    """Centre x where the ball bounces off the right wall."""
    y_min: float
    """Centre y where the ball bounces off the top wall."""
    landing_y: float
    """Centre y where the path ends (the ball reaches the paddle's row)."""
    row_top_lines: tuple[float, ...]
    """Per brick row, top to bottom: centre y at which the ball touches it from above."""
    row_bottom_lines: tuple[float, ...]
    """Per brick row: centre y at which the ball touches it from below."""
    left: float
    """x of the left edge of brick column 0."""
    brick_width: float
    columns: int


def march(
    x: float,
    y: float,
    vx: float,
    vy: float,
    cells: Sequence[Sequence[bool]],
    field: BrickField,
    max_bounces: int = 12,
    hits: set[tuple[int, int]] | None = None,
    points: list[tuple[float, float]] | None = None,
) -> tuple[float, float] | None:
    """``(x, steps)`` where and when the ball first reaches ``field.landing_y`` moving down.

    ``cells[r][c]`` tells whether the brick at row ``r``, column ``c`` is
    intact. ``None`` when the ball does not move vertically or has not reached
    the line after ``max_bounces`` bounces off bricks and the top wall.
    ``hits``, if given, receives the ``(row, column)`` of every brick hit on the way;
    ``points``, if given, the ball centre at every bounce (brick, top and side
    walls) and at the end: the path, for drawing.
    """
    if vy == 0:
        return None
    lo, hi = field.x_min, field.x_max
    span = hi - lo
    period = 2.0 * span
    tops, bottoms = field.row_top_lines, field.row_bottom_lines
    n_rows, last_col = len(tops), field.columns - 1
    left, bw = field.left, field.brick_width
    hit: set[tuple[int, int]] = set() if hits is None else hits
    t = 0.0
    for _ in range(max_bounces + 1):
        if vy > 0:
            rows = [r for r in range(n_rows) if tops[r] > y]
            lines = tops
            end = field.landing_y
        else:
            rows = [r for r in range(n_rows - 1, -1, -1) if bottoms[r] < y]
            lines = bottoms
            end = field.y_min
        bounced = False
        for r in rows:
            line = lines[r]
            dt = (line - y) / vy
            q = (x - lo + vx * dt) % period
            xc = lo + q if q <= span else lo + period - q
            c = int((xc - left) // bw)
            c = 0 if c < 0 else last_col if c > last_col else c
            if cells[r][c] and (r, c) not in hit:
                hit.add((r, c))
                if points is not None:
                    _walls(points, x, y, vx, vy, dt, lo, hi)
                    points.append((xc, line))
                x, y, t = xc, line, t + dt
                vx = vx if q <= span else -vx
                vy = -vy
                bounced = True
                break
        if bounced:
            continue
        dt = (end - y) / vy
        q = (x - lo + vx * dt) % period
        xc = lo + q if q <= span else lo + period - q
        if points is not None:
            _walls(points, x, y, vx, vy, dt, lo, hi)
            points.append((xc, end))
        if vy > 0:
            return xc, t + dt
        x, y, t = xc, end, t + dt  # off the top wall
        vx = vx if q <= span else -vx
        vy = -vy
    return None


def _walls(points: list[tuple[float, float]], x: float, y: float, vx: float, vy: float,
           dt: float, lo: float, hi: float) -> None:
    """Append the side-wall bounces of the straight flight ``(x, y) + (vx, vy) * [0, dt]``."""
    if vx == 0:
        return
    t = 0.0
    while True:
        wall = hi if vx > 0 else lo
        step = (wall - x) / vx
        if step <= 0 or t + step >= dt:
            return
        t += step
        x, y = wall, y + vy * step
        points.append((x, y))
        vx = -vx


def path_hits(x: float, y: float, vx: float, vy: float, cells: Sequence[Sequence[bool]],
              field: BrickField, max_bounces: int, spread: float = 0.0) -> int:
    """Bricks the ball surely hits from ``(x, y)`` (moving up) until it is back down.

    The path is followed from every start ``x + k`` for whole ``k`` within
    ``+-spread`` px and the least number of bricks hit is returned: a path that
    only grazes a brick corner, where a pixel of error decides, counts as none.
    """
    least = None
    k = -int(spread)
    while k <= spread:
        hits: set[tuple[int, int]] = set()
        march(x + k, y, vx, vy, cells, field, max_bounces, hits=hits)
        least = len(hits) if least is None or len(hits) < least else least
        if least == 0:
            return 0
        k += 1
    return least or 0
