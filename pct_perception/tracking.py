"""Tracking one object (a ball) across frames: position, velocity, lost/found.

The tracker is fed one measurement per environment step (a position, or
``None`` when the object was not seen) and keeps:

* the position: the last measurement, or while the object is briefly unseen
  (up to ``lost_after`` steps) the position extrapolated at constant velocity,
  so a one-frame miss does not disturb a controller;
* the velocity in pixels per step, per axis (:class:`AxisVelocity`): games
  move objects by whole pixels at fractional speeds (a ball at 1.5 px/frame
  moves 1, 2, 1, 2, ...), so a frame-to-frame difference jitters and a plain
  mean converges slowly. Instead, every sample since the start of the current
  straight segment bounds the speed (``|p_k - p_0 - v k| <= tolerance``); the
  estimate is the middle of the interval of speeds consistent with all of
  them, whose width shrinks like ``2 * tolerance / k``;
* ``lost``: never seen, or unseen for more than ``lost_after`` steps.

Segments and discontinuities: a change of direction on an axis (a bounce)
starts a new segment there, with the reflected velocity as the provisional
estimate; a sample inconsistent with the segment's interval (the speed
changed) starts a new one from the previous sample. A measurement farther
than ``max_jump`` pixels from the prediction (a ball respawning), or the first
one after being lost, resets the velocity to zero. Each of these increments
``segment``, so that a consumer can cache anything computed from one
straight path.

With ``keep_speed`` (for games whose walls and bounces keep the speed, as
Breakout's do) two of those discontinuities keep the speed instead of
re-estimating it from the next sample or two: a move shorter than expected is
taken as a bounce inside the step (the velocity reverses at once, and the
next sample checks it); and a sample inconsistent with the speed just after a
wall bounce is taken as a wall that reflected a pixel early or late (the
segment is re-anchored at the sample, its speed interval kept).

All units are steps of the caller (environment steps): with frameskip 4 one
step is four emulator frames and velocities are 4x larger.
"""

from __future__ import annotations

import math

from pct_perception.trajectory import reflect

__all__ = ["AxisVelocity", "ObjectTracker"]


class AxisVelocity:
    """Velocity along one axis from whole-pixel positions of an object moving in segments.

    ``tolerance`` bounds the position error of one sample relative to another
    (1 px for positions truncated to whole pixels; more for noisy detections).

    ``bounds=(lo, hi)`` declares reflecting walls on this axis (a ball between
    the side walls). Positions are then *unfolded*: the field is mirrored
    across a wall whenever the mirrored image of a sample is closer to the
    prediction than the sample itself (the object bounced off that wall, even
    in the middle of a step), so a wall bounce is not a change of direction and
    the estimate stays exact across it. The unfolded coordinate is kept as an
    affine map ``u = s * p + c`` of the real one (``s = +-1``); the reported
    ``velocity`` has the sign of the real motion.

    ``keep_speed``: bounces keep the speed (see the module docstring).
    """

    __slots__ = ("tolerance", "velocity", "keep_speed", "_wall_lo", "_wall_hi", "_t0", "_u0",
                 "_lo", "_hi", "_t", "_u", "_p", "_sign", "_v", "_pending", "_s", "_c",
                 "_mirrored_at")

    def __init__(self, tolerance: float = 1.0, bounds: tuple[float, float] | None = None,
                 keep_speed: bool = False) -> None:
        if tolerance < 0:
            raise ValueError("tolerance must be >= 0")
        self.tolerance = float(tolerance)
        self.keep_speed = bool(keep_speed)
        if bounds is not None and not bounds[0] < bounds[1]:
            raise ValueError(f"bounds must satisfy lo < hi, got {bounds}")
        self._wall_lo, self._wall_hi = (float(bounds[0]), float(bounds[1])) if bounds else (None, None)
        self.reset()

    def reset(self, t: int | None = None, p: float | None = None) -> None:
        """Forget the history (velocity 0); optionally start a new one at sample ``(t, p)``."""
        self.velocity = 0.0
        self._v = 0.0  # velocity in unfolded coordinates
        self._pending: float | None = None  # velocity before a suspiciously short move
        self._sign = 0
        self._s, self._c = 1.0, 0.0  # unfolded = s * real + c
        self._mirrored_at: int | None = None  # step of the last wall bounce
        self._t, self._p, self._u = t, p, p
        self._start(t, p)

    def _start(self, t: int | None, u: float | None) -> None:
        self._t0, self._u0 = t, u
        self._lo, self._hi = -math.inf, math.inf

    def _unfold(self, p: float, t: int, dt: int) -> float:
        """Unfolded coordinate of ``p``; mirror the field if the object went through a wall."""
        u = self._s * p + self._c
        reach = abs(self._v) * dt + self.tolerance + 1.0
        wall = None
        if p - self._wall_lo < reach:
            wall = self._wall_lo
        elif self._wall_hi - p < reach:
            wall = self._wall_hi
        if wall is not None:
            u_pred = self._u + self._v * dt
            u_wall = self._s * wall + self._c
            mirrored = 2.0 * u_wall - u
            if abs(mirrored - u_pred) < abs(u - u_pred):
                self._s, self._c = -self._s, 2.0 * u_wall - self._c
                self._mirrored_at = t
                u = mirrored
        return u

    def add(self, t: int, p: float) -> bool:
        """Add the sample ``(t, p)`` (``t`` increasing); return ``True`` if a new segment began."""
        t_last, u_last = self._t, self._u
        if t_last is None or u_last is None or self._t0 is None:
            self.reset(t, p)
            return False
        u = p if self._wall_lo is None else self._unfold(p, t, t - t_last)
        d = u - u_last
        sign = (d > 0) - (d < 0)
        old_sign = self._sign
        pending, self._pending = self._pending, None
        new_segment = False
        if sign and old_sign and sign != old_sign:
            # A bounce: start here; until the next sample, assume a reflection
            # (of the velocity before the bounce, if the last move was cut short by it).
            self._t0, self._u0 = t, u
            self._lo, self._hi = -math.inf, math.inf
            self._v = v = -(pending if pending is not None else self._v)
            new_segment = True
        else:
            k = t - self._t0
            d0 = u - self._u0
            tol = self.tolerance
            lo, hi = (d0 - tol) / k, (d0 + tol) / k
            if lo < self._lo:
                lo = self._lo
            if hi > self._hi:
                hi = self._hi
            if lo > hi and self.keep_speed and self._kept(t, u, d, sign):
                return True
            if lo > hi:
                # The speed changed: the new segment runs from the previous sample.
                # A move shorter than expected may also be a bounce inside the
                # step; remember the old velocity in case the next move reverses.
                k = t - t_last
                if abs(d) < abs(self._v) * k:
                    self._pending = self._v
                self._t0, self._u0 = t_last, u_last
                lo, hi = (d - tol) / k, (d + tol) / k
                new_segment = True
            self._lo, self._hi = lo, hi
            self._v = v = (lo + hi) / 2.0
        if sign:
            self._sign = sign
        self._t, self._p, self._u = t, p, u
        self.velocity = v * self._s
        return new_segment

    def _kept(self, t: int, u: float, d: float, sign: int) -> bool:
        """``keep_speed``: explain a sample off the segment's speed by a bounce; ``True`` if so.

        Just after a wall bounce, the wall reflected a pixel early or late: the segment
        restarts at this sample with its speed interval. A move shorter than expected is a
        bounce inside the step: the velocity (and its interval) reverses from this sample.
        """
        k = t - self._t
        if self._mirrored_at is not None and t - self._mirrored_at <= 1:
            self._t0, self._u0 = t, u
        elif self._v and abs(d) < abs(self._v) * k - 2.0 * self.tolerance:  # or no move at all
            self._t0, self._u0 = t, u
            self._lo, self._hi = -self._hi, -self._lo
            self._sign = -1 if self._v > 0 else 1
            self._v = -self._v
        else:
            return False
        self._t, self._p, self._u = t, self._s * (u - self._c), u
        self.velocity = self._v * self._s
        return True


class ObjectTracker:
    """Position and velocity of one object from per-step measurements.

    Parameters
    ----------
    max_jump:
        A measurement farther than this (pixels, Euclidean) from the predicted
        position is a new object: the velocity restarts from zero.
    lost_after:
        Steps without a measurement after which the object counts as lost.
        Below it, the position is extrapolated (robust to short misses).
    tolerance:
        Position error of a measurement, in pixels (see :class:`AxisVelocity`).
    x_bounds, y_bounds:
        Optional reflecting walls ``(lo, hi)`` per axis (see :class:`AxisVelocity`).
        Extrapolated positions (:meth:`predict`, short misses) reflect off them too.
    keep_speed:
        Bounces keep the speed on both axes (see the module docstring).
    """

    def __init__(self, max_jump: float = 20.0, lost_after: int = 3, tolerance: float = 1.0,
                 x_bounds: tuple[float, float] | None = None,
                 y_bounds: tuple[float, float] | None = None, keep_speed: bool = False) -> None:
        if max_jump <= 0 or lost_after < 0:
            raise ValueError("max_jump must be > 0 and lost_after >= 0")
        self.max_jump = float(max_jump)
        self.lost_after = int(lost_after)
        self._vx = AxisVelocity(tolerance, x_bounds, keep_speed)
        self._vy = AxisVelocity(tolerance, y_bounds, keep_speed)
        self.x_bounds, self.y_bounds = x_bounds, y_bounds
        self.reset()

    def reset(self) -> None:
        """Forget the object (as if never seen)."""
        self.t = 0
        """Number of updates so far."""
        self.x = 0.0
        self.y = 0.0
        self._mx = 0.0  # last measurement
        self._my = 0.0
        self._t_seen = -1
        self.found = False
        """Whether the last update had a measurement."""
        self.ever_seen = False
        self.segment = 0
        """Incremented at every discontinuity and every new straight segment."""
        self._vx.reset()
        self._vy.reset()

    @property
    def vx(self) -> float:
        return self._vx.velocity

    @property
    def vy(self) -> float:
        return self._vy.velocity

    @property
    def steps_since_seen(self) -> int:
        """0 when seen in the last update; large when never seen."""
        return self.t - self._t_seen if self.ever_seen else 1 << 30

    @property
    def lost(self) -> bool:
        """Never seen, or unseen for more than ``lost_after`` steps."""
        return not self.ever_seen or self.t - self._t_seen > self.lost_after

    def predict(self, steps: int = 1) -> tuple[float, float] | None:
        """Where the object should be ``steps`` after the last update (``None`` if lost)."""
        if not self.ever_seen or self.t - self._t_seen > self.lost_after:
            return None
        return self._extrapolate(self.t + steps - self._t_seen)

    def _extrapolate(self, k: int) -> tuple[float, float]:
        """The last measurement moved ``k`` steps at the current velocity, reflecting off the bounds."""
        x = self._mx + self._vx.velocity * k
        y = self._my + self._vy.velocity * k
        xb, yb = self.x_bounds, self.y_bounds
        if xb is not None and not xb[0] <= x <= xb[1]:
            x = reflect(x, *xb)
        if yb is not None and not yb[0] <= y <= yb[1]:
            y = reflect(y, *yb)
        return x, y

    def update(self, position: tuple[float, float] | None) -> None:
        """Advance one step with a measurement ``(x, y)`` or ``None`` (not seen)."""
        self.t = t = self.t + 1
        k = t - self._t_seen
        tracking = self.ever_seen and k - 1 <= self.lost_after  # not lost before this step
        vx, vy = self._vx, self._vy
        if position is None:
            self.found = False
            if tracking:
                self.x, self.y = self._extrapolate(k)
            return
        mx, my = position
        if tracking:
            px, py = self._extrapolate(k)
            tracking = (mx - px) ** 2 + (my - py) ** 2 <= self.max_jump * self.max_jump
        if tracking:
            if vx.add(t, mx) | vy.add(t, my):
                self.segment += 1
        else:  # first sighting, reacquired after being lost, or a jump
            vx.reset(t, mx)
            vy.reset(t, my)
            self.segment += 1
        self.x = self._mx = mx
        self.y = self._my = my
        self._t_seen = t
        self.found = True
        self.ever_seen = True
