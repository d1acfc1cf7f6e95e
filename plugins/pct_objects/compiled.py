"""The optional compiled detector of the ``objects`` perception (``detector: numba``).

The default detector (:class:`pct_objects.perception.Detector`) makes a few
OpenCV calls per object and frame; at frameskip 1 their fixed cost, paid every
emulator frame, is most of the agent's. This one finds every object of a frame
in one call of a function compiled by numba (``pip install 'pctagent[fast]'``),
scanning the frame's bytes directly:

* ``pick: all`` - one pass over the region's rows marks the columns holding a
  selected pixel (a column projection) and the first and last such row;
* ``lowest`` / ``highest`` - rows are tested from the region's picked edge
  inwards until one holds a selected pixel (the edge); then the projection of
  the band of ``band`` rows at that edge gives the box;
* ``rightmost`` / ``leftmost`` - the projection of the whole region gives the
  edge column; then that of the band of columns gives the box.

These are the definitions the default detector computes (its search windows
are only a speed-up), so the boxes are the same: a test compares both on real
and random frames. ``split_wider`` (connected objects inside a wide band) stays
in Python, shared with the default detector. A one-gray-level key (the common
case: "the field's gray" or "the player's gray") runs in a loop the compiler
vectorises; other keys (several colours, RGB) test each pixel.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    from pct_objects.perception import Detector

PICK_CODES = {"all": 0, "lowest": 1, "highest": 2, "rightmost": 3, "leftmost": 4}
"""How the compiled function is told each object's pick."""

INSTALL = "the compiled detector needs numba: pip install 'pctagent[fast]' (or detector: numpy)"

_KERNELS: dict[str, Any] = {}
"""The compiled functions, built on first use (compiling takes seconds; numba caches it on disk)."""


def _build() -> Any:
    """Compile (or load from numba's cache) the function that finds every object of a frame."""
    try:
        import numba
    except ImportError:
        raise ImportError(INSTALL) from None
    jit = numba.njit(cache=True, nogil=True)

    @jit
    def selected(plane, r, c, ch, colours, n, invert):  # pragma: no cover - compiled
        """Is pixel ``c`` of row ``r`` (bytes ``c*ch .. c*ch+ch-1``) selected by the key?"""
        base = c * ch
        for k in range(n):
            same = True
            for j in range(ch):
                if plane[r, base + j] != colours[k, j]:
                    same = False
                    break
            if same:
                return not invert
        return invert

    @jit
    def row_any(plane, r, c0, c1, ch, colours, n, invert):  # pragma: no cover - compiled
        """Does row ``r`` hold a selected pixel in columns ``c0:c1``?"""
        if ch == 1 and n == 1:
            level = colours[0, 0]
            row = plane[r, c0:c1]
            acc = np.uint8(0)
            if invert:  # every value uint8: the loop is vectorised 16 or 32 pixels at a time
                for c in range(row.shape[0]):
                    acc = np.uint8(acc | np.uint8(row[c] ^ level))
            else:
                for c in range(row.shape[0]):
                    acc = np.uint8(acc | np.uint8(row[c] == level))
            return acc != 0
        for c in range(c0, c1):
            if selected(plane, r, c, ch, colours, n, invert):
                return True
        return False

    @jit
    def project(plane, r0, r1, c0, c1, ch, colours, n, invert, cols):  # pragma: no cover
        """Mark in ``cols[:c1 - c0]`` the columns with a selected pixel in rows ``r0:r1``;
        return the first and the last row holding one (-1, -1: none)."""
        first = last = -1
        width = c1 - c0
        for c in range(width):
            cols[c] = 0
        fast = ch == 1 and n == 1
        level = colours[0, 0]
        for r in range(r0, r1):
            acc = np.uint8(0)
            row = plane[r, c0:c1]
            if fast and invert:
                for c in range(width):
                    v = np.uint8(row[c] ^ level)
                    cols[c] = np.uint8(cols[c] | v)
                    acc = np.uint8(acc | v)
            elif fast:
                for c in range(width):
                    v = np.uint8(row[c] == level)
                    cols[c] = np.uint8(cols[c] | v)
                    acc = np.uint8(acc | v)
            else:
                for c in range(width):
                    if selected(plane, r, c0 + c, ch, colours, n, invert):
                        cols[c] = 1
                        acc = np.uint8(1)
            if acc:
                if first < 0:
                    first = r
                last = r
        return first, last

    @jit
    def span(cols, width):  # pragma: no cover - compiled
        """The first and last marked column of a projection (-1, -1: none)."""
        first = -1
        for c in range(width):
            if cols[c]:
                first = c
                break
        if first < 0:
            return -1, -1
        last = first
        for c in range(width - 1, first - 1, -1):
            if cols[c]:
                last = c
                break
        return first, last

    @jit
    def locate(plane, spec, colours, counts, out, cols):  # pragma: no cover - compiled
        """Each object's ``(x0, y0, x1, y1)`` (inclusive, pixels) into ``out`` (-1s: not seen).

        ``spec[i]``: top, bottom, left, right, pick code, band, invert, max_size (0: none);
        ``colours[i, :counts[i]]``: the key's colours as byte strings of ``ch`` bytes."""
        ch = colours.shape[2]
        for i in range(spec.shape[0]):
            top, bottom, left, right = spec[i, 0], spec[i, 1], spec[i, 2], spec[i, 3]
            pick, band, invert, max_size = spec[i, 4], spec[i, 5], spec[i, 6] != 0, spec[i, 7]
            key, n = colours[i], counts[i]
            out[i, 0] = out[i, 1] = out[i, 2] = out[i, 3] = -1
            r0, r1, c0, c1 = top, bottom, left, right
            if pick == 1 or pick == 2:  # lowest / highest: the edge row, then its band
                edge = -1
                if pick == 1:
                    for r in range(bottom - 1, top - 1, -1):
                        if row_any(plane, r, left, right, ch, key, n, invert):
                            edge = r
                            break
                    r0, r1 = max(top, edge + 1 - band), edge + 1
                else:
                    for r in range(top, bottom):
                        if row_any(plane, r, left, right, ch, key, n, invert):
                            edge = r
                            break
                    r0, r1 = edge, min(bottom, edge + band)
                if edge < 0:
                    continue
            elif pick == 3 or pick == 4:  # rightmost / leftmost: the edge column, then its band
                first, _ = project(plane, top, bottom, left, right, ch, key, n, invert, cols)
                if first < 0:
                    continue
                a, b = span(cols, right - left)
                if pick == 3:
                    edge = left + b
                    c0, c1 = max(left, edge + 1 - band), edge + 1
                else:
                    edge = left + a
                    c0, c1 = edge, min(right, edge + band)
            y0, y1 = project(plane, r0, r1, c0, c1, ch, key, n, invert, cols)
            if y0 < 0:
                continue
            a, b = span(cols, c1 - c0)
            x0, x1 = c0 + a, c0 + b
            if max_size > 0 and (x1 - x0 >= max_size or y1 - y0 >= max_size):
                continue
            out[i, 0], out[i, 1], out[i, 2], out[i, 3] = x0, y0, x1, y1

    return locate


def kernel() -> Any:
    """The compiled ``locate`` function (built once per process)."""
    locate = _KERNELS.get("locate")
    if locate is None:
        locate = _KERNELS["locate"] = _build()
    return locate


class CompiledFinder:
    """Finds the boxes of all of a perceiver's objects in one compiled call per frame.

    ``__call__(frame)`` returns, per detector, ``(x0, y0, x1, y1)`` (inclusive,
    frame coordinates) or ``None``, before ``split_wider`` (applied by the
    detector) and, for a detector with ``split_wider``, before ``max_size``.
    """

    def __init__(self, detectors: list[Detector], obs_shape: tuple[int, ...]) -> None:
        self.locate = kernel()
        channels = obs_shape[2] if len(obs_shape) == 3 else 1
        self.rgb = channels > 1
        keys = [d.key for d in detectors]
        most = max(len(k.colours) for k in keys)
        self.spec = np.array([[d.top, d.bottom, d.left, d.right, PICK_CODES[d.pick], d.band,
                               int(d.key.invert),
                               (d.max_size or 0) if d.split_wider is None else 0]
                              for d in detectors], dtype=np.int64)
        self.colours = np.zeros((len(detectors), most, channels), dtype=np.uint8)
        for i, key in enumerate(keys):
            self.colours[i, :len(key.colours)] = key.colours
        self.counts = np.array([len(k.colours) for k in keys], dtype=np.int64)
        self.out = np.full((len(detectors), 4), -1, dtype=np.int64)
        self.cols = np.zeros(obs_shape[1], dtype=np.uint8)

    def __call__(self, frame: np.ndarray) -> list[tuple[int, int, int, int] | None]:
        plane = frame.reshape(frame.shape[0], -1) if self.rgb else frame
        self.locate(plane, self.spec, self.colours, self.counts, self.out, self.cols)
        return [None if rect[0] < 0 else tuple(rect) for rect in self.out.tolist()]
