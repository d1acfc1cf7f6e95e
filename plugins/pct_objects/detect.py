"""Finding and following one named object: its detector on the frame and its track over time.

A :class:`Detector` finds an object every frame by a
:class:`~pct_perception.colour.ColourKey` in its region: the box around the
selected pixels, or, with ``pick``, the one of several nearest an edge; with size
filters or a region of several rectangles the pick is made on a mask of the
region (:meth:`Detector.blobs`). A :class:`Track` turns the boxes into the
object's signals (position, velocity, presence, extent). Both the Python
perceiver (:mod:`pct_objects.perception`) and the compiled one
(:mod:`pct_objects.compiled`) use them.
"""

from __future__ import annotations

from collections import deque

import cv2
import numpy as np

from pct_objects.params import ObjectParams
from pct_perception import Box, ColourKey, find_objects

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

WINDOW_MARGIN = 16
"""A picked object is looked for first within this many px beyond its last edge (a speed-up
only: the result is the same as a search of the whole region)."""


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
