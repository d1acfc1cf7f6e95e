"""The generic object perceiver: named objects by colour and region, configured in YAML.

Each object is found every frame by a :class:`~pct_perception.colour.ColourKey`
in its region (:class:`Detector`): the box around the selected pixels, or,
with ``pick``, the one of several nearest an edge (a band of ``band`` px kept
beyond the picked edge, optionally split into connected objects). With size
filters (``min_area``, ``max_area``), ``pick: largest``, or a region of several
rectangles (``regions``, ``exclude``) the pick is made on a mask of the region
(:meth:`Detector.blobs`: the connected blobs kept, the pixels searched). With
``detector: numba`` the same boxes, and the same signals, come from one compiled
call per frame (:mod:`pct_objects.compiled`). Positions
are box centres (with ``extent: true`` the box's size and edges too);
velocities are displacements over ``velocity_steps`` steps, restarted when the
object jumps (a new one) or is not seen.

One object may be the player, moving along ``axis``; another may be the target
(the ball, the lowest bomb): where it will cross the player's line is
predicted with reflections off the walls
(:func:`pct_perception.trajectory.line_crossing`), which gives the generic
signals the four-level tree perceives (``distance``, ``player_v``).
"""

from __future__ import annotations

import math
from collections import deque

import cv2
import numpy as np

from pct_core.api import LABEL_COLOURS, Annotation, Box as ShapeBox, EnvInfo, Point
from pct_objects.params import ObjectParams, ObjectsParams
from pct_perception import Box, ColourKey, find_objects, line_crossing

PER_OBJECT = {
    "x": "centre column of {name} (px; the last seen value while absent)",
    "y": "centre row of {name} (px)",
    "vx": "horizontal velocity of {name} (px per step, + right)",
    "vy": "vertical velocity of {name} (px per step, + down)",
    "present": "1 while {name} is seen, else 0",
    "absent": "1 while {name} is not seen, else 0",
}
EXTENT = {
    "w": "box width of {name} (px; 0 before it is first seen, the last seen value while absent)",
    "h": "box height of {name} (px)",
    "left": "first column of {name} (px)",
    "right": "last column of {name} (px)",
    "top": "first row of {name} (px)",
    "bottom": "last row of {name} (px)",
}
"""Signals of an object with ``extent: true`` (after all the others: the signals of specs
without it are unchanged)."""
PLAYER = {
    "player_pos": "the player's position along its axis (px)",
    "player_v": "the player's velocity along its axis (px per step)",
}
TARGET = {
    "target_pos": "where the target will cross the player's line, along the axis (px; its "
                  "position now while it is not approaching, the last value while absent)",
    "target_steps": "steps until the target crosses the player's line (0 if not approaching)",
    "target_present": "1 while the target is seen, else 0",
    "distance": "player_pos - target_pos (px): what the top unit keeps at 0",
}

WINDOW_MARGIN = 16
"""A picked object is looked for first within this many px beyond its last edge (a speed-up
only: the result is the same as a search of the whole region)."""


def signals_for(params: ObjectsParams) -> dict[str, str]:
    """The signals of a perceiver built from ``params``, in a stable order."""
    signals: dict[str, str] = {}
    for name in params.objects:
        for suffix, text in PER_OBJECT.items():
            signals[f"{name}_{suffix}"] = text.format(name=name)
    if params.player is not None:
        signals.update(PLAYER)
    if params.target is not None:
        signals.update(TARGET)
    for name, spec in params.objects.items():
        if spec.extent:
            for suffix, text in EXTENT.items():
                signals[f"{name}_{suffix}"] = text.format(name=name)
    return signals


def documented_signals() -> dict[str, str]:
    """The signal patterns, for ``pct plugins`` (names depend on the YAML's objects)."""
    signals = {f"<object>_{suffix}": text.format(name="the object")
               for suffix, text in PER_OBJECT.items()}
    signals.update({name: text + " (with player)" for name, text in PLAYER.items()})
    signals.update({name: text + " (with target)" for name, text in TARGET.items()})
    signals.update({f"<object>_{suffix}": text.format(name="the object") + " (with extent: true)"
                    for suffix, text in EXTENT.items()})
    return signals


class Plane:
    """One colour key's selection (:meth:`ColourKey.select`) over the union of the regions of
    the objects that share the key, made once per frame: objects with the same key (Kaboom!'s
    buckets and bombs: "not the field") pay for one colour test, not one each."""

    __slots__ = ("key", "top", "bottom", "left", "right", "selection", "bpp")

    def __init__(self, key: ColourKey, top: int, bottom: int, left: int, right: int) -> None:
        self.key, self.top, self.bottom, self.left, self.right = key, top, bottom, left, right
        self.selection: np.ndarray | None = None
        self.bpp = 1

    def update(self, frame: np.ndarray) -> None:
        """Select this frame's pixels (into the last frame's array when the key allows it)."""
        self.selection, self.bpp = self.key.select(
            frame[self.top:self.bottom, self.left:self.right], out=self.selection)


class Detector:
    """Finds one object's box in a frame: colour key, region, pick.

    The pixels come from the key's :class:`Plane` (one colour test per key and
    frame); what costs per object is ``cv2.boundingRect`` over parts of it. A
    picked object (``lowest`` ...) is looked for first in a window from the
    picked edge of the region to :data:`WINDOW_MARGIN` px beyond where its edge
    was last seen, and in the rest of the region only if the window holds
    nothing. When the window holds anything, the region's picked edge is in
    it, so the result is the same as a search of the whole region, only
    cheaper.
    """

    __slots__ = ("key", "plane", "top", "bottom", "left", "right", "pick", "band", "split_wider",
                 "max_size", "min_area", "max_area", "filtered", "allowed", "rects",
                 "masked", "along_x", "last_edge")

    def __init__(self, spec: ObjectParams, pick: str, along_x: bool, shape: tuple[int, ...]) -> None:
        colours = spec.colours if spec.colours is not None else spec.not_colours
        self.key = ColourKey(colours or (), invert=spec.not_colours is not None)
        self.top, self.bottom = spec.rows[0], min(spec.rows[1], shape[0])
        self.left, self.right = spec.columns[0], min(spec.columns[1], shape[1])
        if self.top >= self.bottom or self.left >= self.right:
            raise ValueError(f"region rows {list(spec.rows)} columns {list(spec.columns)} lies "
                             f"outside the {shape[0]}x{shape[1]} frame")
        self.pick, self.band, self.split_wider = pick, spec.band, spec.split_wider
        self.max_size = spec.max_size
        self.min_area, self.max_area = spec.min_area, spec.max_area
        self.filtered = spec.filtered
        """Blobs looked at: the pick is made on :meth:`blobs`' mask, not on the plane."""
        self.rects = (self._clip(spec.regions or ()), self._clip(spec.exclude))
        """The ``regions`` and the ``exclude`` rectangles, clipped to the region."""
        self.allowed = self._allowed() if spec.masked else None
        """The region's 0/255 mask of the pixels searched (``regions`` minus ``exclude``)."""
        self.masked = self.filtered or spec.masked
        self.along_x = along_x
        self.plane = Plane(self.key, self.top, self.bottom, self.left, self.right)
        self.last_edge: int | None = None

    def _clip(self, rects: list[tuple[int, int, int, int]] | tuple
              ) -> list[tuple[int, int, int, int]]:
        """Rectangles ``(top, bottom, left, right)`` clipped to the region (the empty ones
        dropped)."""
        clipped = [(max(r0, self.top), min(r1, self.bottom), max(c0, self.left),
                    min(c1, self.right)) for r0, r1, c0, c1 in rects]
        return [r for r in clipped if r[0] < r[1] and r[2] < r[3]]

    def _allowed(self) -> np.ndarray:
        include, exclude = self.rects
        top, left = self.top, self.left
        allowed = np.zeros((self.bottom - top, self.right - left), dtype=np.uint8)
        for r0, r1, c0, c1 in include or [(top, self.bottom, left, self.right)]:
            allowed[r0 - top:r1 - top, c0 - left:c1 - left] = 255
        for r0, r1, c0, c1 in exclude:
            allowed[r0 - top:r1 - top, c0 - left:c1 - left] = 0
        return allowed

    def reset(self) -> None:
        """Forget where the picked object was (the next search covers the region)."""
        self.last_edge = None

    def _rect(self, r0: int, r1: int, c0: int, c1: int) -> tuple[int, int, int, int] | None:
        """``(x0, y0, x1, y1)`` (inclusive, frame coordinates) of the selected pixels in rows
        ``r0:r1`` and columns ``c0:c1`` of the frame (inside the plane), or ``None``."""
        plane = self.plane
        bpp, top, left = plane.bpp, plane.top, plane.left
        x, y, w, h = cv2.boundingRect(
            plane.selection[r0 - top:r1 - top, (c0 - left) * bpp:(c1 - left) * bpp])
        if w == 0:
            return None
        if bpp == 1:
            return x + c0, y + r0, x + w - 1 + c0, y + h - 1 + r0
        return x // bpp + c0, y + r0, (x + w - 1) // bpp + c0, y + h - 1 + r0

    def find(self, frame: np.ndarray) -> tuple[int, int, int, int] | None:
        """The object's ``(x0, y0, x1, y1)`` (inclusive, frame coordinates), or ``None`` if not
        seen (:attr:`Track.box` makes a :class:`Box` of it). The plane must hold ``frame``'s
        selection (:meth:`Plane.update`)."""
        pick = self.pick
        if self.masked:
            mask = self.blobs(frame)
            return self.finish(mask_pick(mask, pick, self.band, self.top, self.left), frame, mask)
        if pick == "all":
            rect = self._rect(self.top, self.bottom, self.left, self.right)
        else:
            rect = self._pick(pick)
        return self.finish(rect, frame)

    def blobs(self, frame: np.ndarray) -> np.ndarray:
        """The region's mask (``uint8``, non-zero where kept) of the connected blobs (8-connected) that pass
        ``min_area`` / ``max_area``, and with ``pick: largest`` only the largest of them (ties:
        the one whose first pixel, row by row, comes first), among the pixels ``regions`` and
        ``exclude`` leave (without size filters or largest: those pixels)."""
        selection = self.key.mask(frame[self.top:self.bottom, self.left:self.right])
        if self.allowed is not None:
            selection = cv2.bitwise_and(selection, self.allowed)
        if not self.filtered:
            return selection
        count, labels, stats, _ = cv2.connectedComponentsWithStats(selection, connectivity=8,
                                                                   ltype=cv2.CV_32S)
        area = stats[:, cv2.CC_STAT_AREA]
        keep = np.ones(count, dtype=bool)
        keep[0] = False  # the background
        if self.min_area is not None:
            keep &= area >= self.min_area
        if self.max_area is not None:
            keep &= area <= self.max_area
        if self.pick == "largest" and keep.any():
            best = np.flatnonzero(keep & (area == area[keep].max()))
            if len(best) > 1:  # the first in raster order (OpenCV's label order is its own)
                flat = labels.ravel()
                best = best[np.argmin([np.argmax(flat == label) for label in best])]
            keep[:] = False
            keep[int(np.atleast_1d(best)[0])] = True
        return keep.view(np.uint8)[labels]

    def finish(self, rect: tuple[int, int, int, int] | None, frame: np.ndarray,
               mask: np.ndarray | None = None) -> tuple[int, int, int, int] | None:
        """``split_wider`` (with a pick) and ``max_size`` applied to the box of the picked band;
        ``mask``: :meth:`blobs`' (made here if needed and not given)."""
        if rect is not None and self.split_wider is not None and self.pick != "all":
            x0, y0, x1, y1 = rect
            if (x1 - x0 if self.along_x else y1 - y0) >= self.split_wider:
                if self.masked:
                    if mask is None:
                        mask = self.blobs(frame)
                    part = mask[y0 - self.top:y1 + 1 - self.top,
                                x0 - self.left:x1 + 1 - self.left]
                else:
                    part = self.key.mask(frame[y0:y1 + 1, x0:x1 + 1])
                box = self._nearest_part(part, (x0, y0))
                if box is not None:
                    rect = box.x, box.y, box.right, box.bottom
        size = self.max_size
        if rect is not None and size is not None and (rect[2] - rect[0] >= size
                                                      or rect[3] - rect[1] >= size):
            return None
        return rect

    def _pick(self, pick: str) -> tuple[int, int, int, int] | None:
        """The rect of the band of ``band`` rows (columns) at the picked edge of the selection."""
        top, bottom, left, right, band = self.top, self.bottom, self.left, self.right, self.band
        last, rect_of = self.last_edge, self._rect
        rows = pick == "lowest" or pick == "highest"
        lo, hi = (top, bottom) if rows else (left, right)
        # the window [a, b): from the picked edge to a margin beyond the last edge seen
        if pick == "lowest" or pick == "rightmost":
            far = True
            a, b = (lo if last is None else max(lo, last - WINDOW_MARGIN)), hi
            rest = lo, a
        else:
            far = False
            a, b = lo, (hi if last is None else min(hi, last + WINDOW_MARGIN + 1))
            rest = b, hi
        rect = rect_of(a, b, left, right) if rows else rect_of(top, bottom, a, b)
        if rect is None and rest[0] < rest[1]:
            a, b = rest
            rect = rect_of(a, b, left, right) if rows else rect_of(top, bottom, a, b)
        if rect is None:
            self.last_edge = None
            return None
        near, far_side = (rect[1], rect[3]) if rows else (rect[0], rect[2])
        if far:  # the band [edge + 1 - band, edge]
            self.last_edge = edge = far_side
            b0, b1 = max(lo, edge + 1 - band), edge + 1
        else:  # the band [edge, edge + band - 1]
            self.last_edge = edge = near
            b0, b1 = edge, min(hi, edge + band)
        if a <= b0 and b1 <= b and b0 <= near and far_side < b1:
            return rect  # the band lies in the part searched, and all it selected lies in the band
        return rect_of(b0, b1, left, right) if rows else rect_of(top, bottom, b0, b1)

    def _nearest_part(self, part: np.ndarray, offset: tuple[int, int]) -> Box | None:
        """The connected object of a band's mask ``part`` nearest the picked edge."""
        boxes = find_objects(part, offset=offset)
        if not boxes:
            return None
        edge = {"lowest": lambda b: -b.bottom, "highest": lambda b: b.y,
                "rightmost": lambda b: -b.right, "leftmost": lambda b: b.x}[self.pick]
        return min(boxes, key=edge)


def mask_pick(mask: np.ndarray, pick: str, band: int, top: int,
              left: int) -> tuple[int, int, int, int] | None:
    """The picked box ``(x0, y0, x1, y1)`` (frame coordinates: the mask's corner is ``(left,
    top)``) of a region's mask, by the definition: ``all`` / ``largest`` the box around every
    pixel, the others the box of the band of ``band`` rows (columns) at the picked edge."""
    rows, cols = mask.any(axis=1), mask.any(axis=0)
    if not rows.any():
        return None
    if pick in ("lowest", "highest"):
        edge = len(rows) - 1 - int(np.argmax(rows[::-1])) if pick == "lowest" else int(np.argmax(rows))
        r0, r1 = (max(0, edge + 1 - band), edge + 1) if pick == "lowest" else \
            (edge, min(len(rows), edge + band))
        cols = mask[r0:r1].any(axis=0)
        rows = np.zeros_like(rows)
        rows[r0:r1] = mask[r0:r1].any(axis=1)
    elif pick in ("rightmost", "leftmost"):
        edge = len(cols) - 1 - int(np.argmax(cols[::-1])) if pick == "rightmost" else int(np.argmax(cols))
        c0, c1 = (max(0, edge + 1 - band), edge + 1) if pick == "rightmost" else \
            (edge, min(len(cols), edge + band))
        rows = mask[:, c0:c1].any(axis=1)
        cols = np.zeros_like(cols)
        cols[c0:c1] = mask[:, c0:c1].any(axis=0)
    ys, xs = np.flatnonzero(rows), np.flatnonzero(cols)
    return (int(xs[0]) + left, int(ys[0]) + top, int(xs[-1]) + left, int(ys[-1]) + top)


def share_planes(detectors: list[Detector]) -> list[Plane]:
    """Give detectors with the same colour key one :class:`Plane` over the box around their
    regions; the planes to update each frame."""
    groups: dict[tuple, list[Detector]] = {}
    for det in detectors:
        groups.setdefault((det.key.colours, det.key.invert), []).append(det)
    planes = []
    for group in groups.values():
        plane = Plane(group[0].key, min(d.top for d in group), max(d.bottom for d in group),
                      min(d.left for d in group), max(d.right for d in group))
        for det in group:
            det.plane = plane
        planes.append(plane)
    return planes


class Track:
    """One object's position, velocity and presence, and its signal names."""

    __slots__ = ("name", "detector", "max_jump", "history", "steps", "frames", "x", "y", "vx",
                 "vy", "rect", "keys", "extent_keys", "extent")

    def __init__(self, name: str, detector: Detector, max_jump: float, steps: int,
                 frames: int = 1, extent: bool = False) -> None:
        self.name, self.detector, self.max_jump, self.steps = name, detector, max_jump, steps
        self.frames = frames
        """Emulator frames per step that velocities are divided by (1: px per step)."""
        self.keys = tuple(f"{name}_{suffix}" for suffix in PER_OBJECT)
        self.extent_keys = tuple(f"{name}_{suffix}" for suffix in EXTENT) if extent else ()
        """The :data:`EXTENT` signals' names (none without ``extent: true``)."""
        self.history: deque[tuple[float, float]] = deque(maxlen=steps + 1)
        self.reset()

    def reset(self) -> None:
        self.history.clear()
        det = self.detector
        det.reset()
        self.x = (det.left + det.right - 1) / 2.0
        self.y = (det.top + det.bottom - 1) / 2.0
        self.vx = self.vy = 0.0
        self.rect: tuple[int, int, int, int] | None = None
        self.extent = (0.0, 0.0, self.x, self.x, self.y, self.y)
        """w, h, left, right, top, bottom: the last box seen (the region's centre before)."""

    @property
    def box(self) -> Box | None:
        """The object's box in the last frame, or ``None`` if it was not seen."""
        rect = self.rect
        if rect is None:
            return None
        x0, y0, x1, y1 = rect
        return Box(x0, y0, x1 - x0 + 1, y1 - y0 + 1)

    def see(self, rect: tuple[int, int, int, int] | None, signals: dict[str, float]) -> None:
        """Take this frame's box (``None``: not seen) and write the object's signals."""
        self.rect = rect
        history = self.history
        kx, ky, kvx, kvy, kp, ka = self.keys
        if rect is None:
            history.clear()
            self.vx = self.vy = 0.0
            signals[kx], signals[ky], signals[kvx], signals[kvy] = self.x, self.y, 0.0, 0.0
            signals[kp], signals[ka] = 0.0, 1.0
            return
        x0, y0, x1, y1 = rect
        if self.extent_keys:  # (written after every other signal: ObjectsPerceiver.perceive)
            self.extent = (float(x1 - x0 + 1), float(y1 - y0 + 1), float(x0), float(x1),
                           float(y0), float(y1))
        x, y = (x0 + x1) / 2.0, (y0 + y1) / 2.0
        if history:
            px, py = history[-1]
            if abs(x - px) > self.max_jump or abs(y - py) > self.max_jump:
                history.clear()
        history.append((x, y))
        n = len(history) - 1
        if n:
            hx, hy = history[0]
            vx, vy = (x - hx) / n, (y - hy) / n
            if self.frames != 1:
                vx, vy = vx / self.frames, vy / self.frames
            self.vx, self.vy = vx, vy
        else:
            self.vx = self.vy = vx = vy = 0.0
        self.x, self.y = x, y
        signals[kx], signals[ky], signals[kvx], signals[kvy] = x, y, vx, vy
        signals[kp], signals[ka] = 1.0, 0.0


def _resolve_pick(spec: ObjectParams, player: ObjectParams | None, axis: str) -> str:
    """``nearest`` becomes the edge facing the player's region (``ObjectsParams`` refuses it
    without a player)."""
    if spec.pick != "nearest" or player is None:
        return spec.pick
    if axis == "x":
        return "lowest" if sum(spec.rows) < sum(player.rows) else "highest"
    return "rightmost" if sum(spec.columns) < sum(player.columns) else "leftmost"


class ObjectsPerceiver:
    """Signals of every object, of the player along its axis, and of the target's crossing."""

    def __init__(self, params: ObjectsParams, env: EnvInfo) -> None:
        rgb = len(env.obs_shape) == 3
        for name, spec in params.objects.items():
            for colour in (spec.colours or spec.not_colours or ()):
                if isinstance(colour, int) == rgb:
                    want = "[r, g, b] colours" if rgb else "gray levels"
                    raise ValueError(f"object {name!r}: {env.obs_type} frames need {want}, "
                                     f"got {colour!r}")
        self.params = params
        self.axis_x = params.axis == "x"
        # velocity_unit frame: displacements per emulator frame, so one spec reads the same
        # speeds at frameskip 1 and 4 (and target_steps counts frames)
        frames = env.frameskip if params.velocity_unit == "frame" else 1
        player_spec = params.objects[params.player] if params.player is not None else None
        self.tracks = [Track(name, Detector(spec, _resolve_pick(spec, player_spec, params.axis),
                                            self.axis_x, env.obs_shape),
                             spec.max_jump, params.velocity_steps, frames, spec.extent)
                       for name, spec in params.objects.items()]
        self.extent_tracks = [t for t in self.tracks if t.extent_keys]
        detectors = [t.detector for t in self.tracks]
        names = [t.name for t in self.tracks]
        player_index = names.index(params.player) if params.player is not None else -1
        target_index = names.index(params.target) if params.target is not None else -1
        self.walls, self.target_before = (0.0, 1.0), False
        if target_index >= 0 and player_spec is not None:  # (a target needs a player)
            target_spec = params.objects[params.target]  # type: ignore[index]
            span = target_spec.columns if self.axis_x else target_spec.rows
            self.walls = params.walls or (float(span[0]), float(span[1] - 1))
            # Which side of the player the target comes from: its region's centre against the player's.
            if self.axis_x:
                self.target_before = sum(target_spec.rows) < sum(player_spec.rows)
            else:
                self.target_before = sum(target_spec.columns) < sum(player_spec.columns)
        self._compiled = None
        self.planes: list[Plane] = []
        if params.detector == "numba":
            from pct_objects.compiled import CompiledPerception

            # boxes, tracks and signals in one compiled call per frame (walls: low < high, as
            # ObjectsParams checks)
            self._compiled = CompiledPerception(
                detectors, names, list(signals_for(params)), env.obs_shape,
                max_jumps=[spec.max_jump for spec in params.objects.values()],
                velocity_steps=params.velocity_steps, velocity_frames=frames,
                axis_x=self.axis_x,
                player=player_index, target=target_index, line=params.line,
                target_before=self.target_before, walls=self.walls)
            self.tracks = self._compiled.tracks  # type: ignore[assignment]
            self.perceive = self._compiled.perceive_function(self)  # type: ignore[method-assign]
            # the values by position too (pct_core.api.PositionalPerceiver): the agent steps
            # through these, with no dict built per frame
            self.signal_order = self._compiled.keys
            self.perceive_values = self._compiled.values_function()
        else:
            self.planes = share_planes([d for d in detectors if not d.masked])
        self.player = self.tracks[player_index] if player_index >= 0 else None
        self.target = self.tracks[target_index] if target_index >= 0 else None
        self.signals: dict[str, float] = {}
        self._crossing: tuple[float, float] | None = None

    @property
    def crossing(self) -> tuple[float, float] | None:
        """Where the target will cross the player's line, ``(x, y)``, as last perceived."""
        if self._compiled is not None:
            return self._compiled.crossing
        return self._crossing

    def reset(self, frame: np.ndarray) -> None:
        if self._compiled is not None:
            self._compiled.reset()
        else:
            for track in self.tracks:
                track.reset()
        self.signals = {}
        self._crossing = None
        self.perceive(frame)

    def _line(self) -> float:
        """The player's line: the param, or the player's edge facing the target."""
        line = self.params.line
        if line is not None:
            return line
        player = self.player
        assert player is not None  # (a target needs a player)
        rect = player.rect
        if rect is None:
            return player.y if self.axis_x else player.x
        if self.axis_x:
            return float(rect[1] if self.target_before else rect[3])
        return float(rect[0] if self.target_before else rect[2])

    def _find_numpy(self, frame: np.ndarray) -> list[tuple[int, int, int, int] | None]:
        """Every object's box (the default detector: OpenCV calls per colour key and object)."""
        for plane in self.planes:
            plane.update(frame)
        return [track.detector.find(frame) for track in self.tracks]

    def perceive(self, frame: np.ndarray) -> dict[str, float]:
        # (with the compiled perception, CompiledPerception.perceive_function replaces this)
        s = self.signals
        for track, rect in zip(self.tracks, self._find_numpy(frame)):
            track.see(rect, s)
        player = self.player
        if player is None:  # (no player, no target)
            for track in self.extent_tracks:
                s.update(zip(track.extent_keys, track.extent))
            return s
        axis_x = self.axis_x
        pos = player.x if axis_x else player.y
        s["player_pos"] = pos
        s["player_v"] = player.vx if axis_x else player.vy
        target = self.target
        if target is not None:
            if target.rect is not None:
                line = self._line()
                lo, hi = self.walls
                if axis_x:
                    crossing = line_crossing(target.y, target.vy, line, target.x, target.vx, lo, hi)
                    now = target.x
                else:
                    crossing = line_crossing(target.x, target.vx, line, target.y, target.vy, lo, hi)
                    now = target.y
                if crossing is not None and math.isfinite(crossing.position):
                    s["target_pos"], s["target_steps"] = crossing.position, crossing.steps
                    self._crossing = ((crossing.position, line) if axis_x
                                     else (line, crossing.position))
                else:
                    s["target_pos"], s["target_steps"] = now, 0.0
                    self._crossing = None
                s["target_present"] = 1.0
            else:
                s.setdefault("target_pos", pos)
                s["target_steps"], s["target_present"] = 0.0, 0.0
                self._crossing = None
            s["distance"] = pos - s["target_pos"]
        for track in self.extent_tracks:
            s.update(zip(track.extent_keys, track.extent))
        return s

    def annotations(self) -> list[Annotation]:
        """Boxes of the objects seen, labelled with their names (the player in the paddle's
        colour, the target in the ball's), and the predicted crossing."""
        shapes: list[Annotation] = []
        for track in self.tracks:
            box = track.box
            if box is None:
                continue
            role = "paddle" if track is self.player else "ball" if track is self.target else ""
            shapes.append(ShapeBox(box.x, box.y, box.w, box.h, track.name,
                                   LABEL_COLOURS.get(role)))
        if self.crossing is not None:
            shapes.append(Point(self.crossing[0], self.crossing[1], "crossing"))
        return shapes
