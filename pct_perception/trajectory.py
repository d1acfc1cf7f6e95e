"""Trajectory prediction ("ray tracing") for a point moving between two walls.

A ball moving at a constant velocity ``(vx, vy)`` (pixels per step) between
two parallel reflecting walls: where will it cross a given line, and how many
steps from now? For Breakout the line is the paddle's row (horizontal,
``y = c``) and the walls are the side walls; for Pong it is the paddle's
column (vertical, ``x = c``) and the walls are the top and bottom of the field.

Reflections are computed in closed form by *unfolding*: a point bouncing
between ``lo`` and ``hi`` is at the mirror image of a point moving freely on a
line, folded back into ``[lo, hi]`` with period ``2 * (hi - lo)``. There is no
stepping loop, so the cost does not grow with the distance.

Pure maths on floats, no game knowledge: walls, lines and velocities are all
arguments.
"""

from __future__ import annotations

import math
from typing import NamedTuple

__all__ = [
    "Crossing",
    "reflect",
    "advance",
    "steps_to_reach",
    "line_crossing",
    "crossing_horizontal",
    "crossing_vertical",
]


class Crossing(NamedTuple):
    """Where and when a moving point reaches a line.

    Immutable; a named tuple rather than a frozen dataclass because it is made
    every frame (a frozen dataclass costs about 1 us to build, this a fifth of it).
    """

    position: float
    """Coordinate along the line (x for a horizontal line, y for a vertical one)."""
    steps: float
    """Steps from now until the crossing (fractional; 0 when already on the line)."""
    bounces: int
    """Number of reflections off the side walls on the way."""
    velocity: float
    """The point's velocity along the line at the crossing (its sign after the bounces)."""


def _check_walls(lo: float, hi: float) -> float:
    span = hi - lo
    if not span > 0:
        raise ValueError(f"walls must satisfy lo < hi, got lo={lo}, hi={hi}")
    return span


def reflect(p: float, lo: float, hi: float) -> float:
    """Fold the free position ``p`` into ``[lo, hi]`` by mirror reflections."""
    span = _check_walls(lo, hi)
    q = (p - lo) % (2.0 * span)
    return lo + (q if q <= span else 2.0 * span - q)


def advance(p: float, v: float, steps: float, lo: float, hi: float) -> tuple[float, float, int]:
    """Position, velocity and number of bounces after moving ``steps`` at ``v`` between walls.

    ``p`` should lie in ``[lo, hi]``; a point exactly on a wall keeps its
    velocity (it reflects on the next movement).
    """
    span = hi - lo
    if not span > 0:  # _check_walls inline: this runs every frame
        _check_walls(lo, hi)
    u = p - lo + v * steps  # free (unfolded) position, relative to lo
    q = u % (2.0 * span)
    if q <= span:
        pos, vel = lo + q, v
    else:
        pos, vel = lo + 2.0 * span - q, -v
    bounces = math.floor(u / span) if u >= 0 else math.ceil(-u / span)  # ints already
    return pos, vel, bounces


def steps_to_reach(p: float, v: float, target: float) -> float | None:
    """Steps until a point at ``p`` moving at ``v`` reaches ``target``; ``None`` if it never does."""
    d = target - p
    if d == 0:
        return 0.0
    if v == 0 or (d > 0) != (v > 0):
        return None
    return d / v


def line_crossing(
    p: float,
    v: float,
    target: float,
    q: float,
    u: float,
    lo: float,
    hi: float,
    far_wall: float | None = None,
    max_steps: float = math.inf,
) -> Crossing | None:
    """Generic form of :func:`crossing_horizontal` / :func:`crossing_vertical`.

    The point moves at ``v`` along the axis *normal* to the target line (its
    coordinate ``p``, the line at ``target``), and at ``u`` along the line
    (coordinate ``q``, reflecting walls at ``lo`` and ``hi``). When it moves
    away from the line it is reflected by ``far_wall`` (a wall parallel to the
    line, behind the point), if given; otherwise there is no crossing.
    Crossings further than ``max_steps`` away are reported as ``None``.
    """
    steps = steps_to_reach(p, v, target)
    if steps is None and far_wall is not None:
        to_wall = steps_to_reach(p, v, far_wall)
        if to_wall is not None:
            steps = to_wall + abs(target - far_wall) / abs(v)
    if steps is None or steps > max_steps:
        return None
    pos, vel, bounces = advance(q, u, steps, lo, hi)
    return Crossing(pos, steps, bounces, vel)


def crossing_horizontal(
    x: float,
    y: float,
    vx: float,
    vy: float,
    line_y: float,
    wall_left: float,
    wall_right: float,
    far_wall_y: float | None = None,
    max_steps: float = math.inf,
) -> Crossing | None:
    """Where a point reaches the horizontal line ``y = line_y`` (Breakout's paddle row).

    It reflects off the vertical walls ``x = wall_left`` and ``x = wall_right``;
    if it moves away from the line, off the horizontal wall ``y = far_wall_y``
    first (``None``: no crossing). ``Crossing.position`` is the x of the crossing.
    """
    return line_crossing(y, vy, line_y, x, vx, wall_left, wall_right, far_wall_y, max_steps)


def crossing_vertical(
    x: float,
    y: float,
    vx: float,
    vy: float,
    line_x: float,
    wall_top: float,
    wall_bottom: float,
    far_wall_x: float | None = None,
    max_steps: float = math.inf,
) -> Crossing | None:
    """Where a point reaches the vertical line ``x = line_x`` (Pong's paddle column).

    It reflects off the horizontal walls ``y = wall_top`` and ``y = wall_bottom``;
    ``Crossing.position`` is the y of the crossing.
    """
    return line_crossing(x, vx, line_x, y, vy, wall_top, wall_bottom, far_wall_x, max_steps)
