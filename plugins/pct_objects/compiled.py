"""The optional compiled detector of the ``objects`` perception (``detector: numba``).

The default detector (:class:`pct_objects.detect.Detector`) makes a few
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
  edge column; then that of the band of columns gives the box;
* with ``min_area`` / ``max_area`` or ``pick: largest`` - the region's connected
  blobs are labelled (one pass with a union-find), the mask of those kept is
  made, and the pick above is made on that mask; with ``regions`` / ``exclude``
  the mask holds only the pixels of their rectangles.

These are the definitions the default detector computes (its search windows
are only a speed-up), so the boxes are the same: a test compares both on real
and random frames. A one-gray-level key (the common case: "the field's gray" or
"the player's gray") runs in a loop the compiler vectorises; other keys (several
colours, RGB) test each pixel.

The same call then does the signals' bookkeeping (:class:`CompiledPerception`):
every object's position, velocity and presence, the player's signals and the
target's crossing of the player's line, into one float array that ``perceive``
copies into the signals dict, so a frame costs one compiled call and one dict
update instead of some thirty Python-level operations per object. The agent
steps it through ``perceive_values`` (:meth:`CompiledPerception.values_function`),
the array's values as a list in the order of the signals, with no dict at all
(:class:`pct_core.api.PositionalPerceiver`). The numbers
are those of the Python bookkeeping (:class:`pct_objects.detect.Track`,
``ObjectsPerceiver.perceive``, :func:`pct_perception.line_crossing`): the same
floating-point operations in the same order (the tests compare both detectors'
signals, and the ``pct trace`` CSVs are byte-identical). ``split_wider``
(connected objects inside a wide band) stays in Python, shared with the default
detector: a frame in which a picked object with it is that wide takes a second
call (the bookkeeping) after the split.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any

import numpy as np

from pct_perception import optional

if TYPE_CHECKING:
    from pct_objects.detect import Detector

PICK_CODES = {"all": 0, "lowest": 1, "highest": 2, "rightmost": 3, "leftmost": 4, "largest": 5}
"""How the compiled function is told each object's pick."""

INSTALL = "the compiled detector needs numba: pip install 'pctagent[fast]' (or detector: numpy)"

def kernel() -> Any:
    """The compiled ``locate`` function (numba compiles it at its first call, or loads it from
    its on-disk cache; Python's import keeps the module, so this is cheap after the first)."""
    return optional.compiled("pct_objects._kernel", "locate", INSTALL)


class CompiledFinder:
    """Finds the boxes of all of a perceiver's objects in one compiled call per frame.

    ``__call__(frame)`` returns, per detector, ``(x0, y0, x1, y1)`` (inclusive,
    frame coordinates) or ``None``, before ``split_wider`` (applied by the
    detector) and, for a detector with ``split_wider``, before ``max_size``.
    """

    def __init__(self, detectors: list[Detector], obs_shape: tuple[int, ...]) -> None:
        self.locate = kernel()
        from pct_objects._kernel import FIELDS, HEADER

        channels = obs_shape[2] if len(obs_shape) == 3 else 1
        self.rgb = channels > 1
        most = max(len(d.key.colours) for d in detectors)
        most_rects = max(len(d.rects[0]) + len(d.rects[1]) for d in detectors)
        rows = []
        for d in detectors:
            colours = [byte for colour in d.key.colours for byte in colour]
            colours += [0] * (most * channels - len(colours))
            rects = [v for rect in (*d.rects[0], *d.rects[1]) for v in rect]
            rects += [0] * (4 * most_rects - len(rects))
            max_size = (d.max_size or 0) if d.split_wider is None else 0
            rows.append([d.top, d.bottom, d.left, d.right, PICK_CODES[d.pick], d.band,
                         int(d.key.invert), max_size, d.min_area or 0, d.max_area or 0,
                         len(d.key.colours), len(d.rects[0]), len(d.rects[1]), *colours,
                         *rects, -1, -1, -1, -1])
        assert all(len(row) == FIELDS + most * channels + 4 * most_rects + 4 for row in rows)
        self.state = np.array([len(detectors), channels, most, most_rects]
                              + [v for row in rows for v in row], dtype=np.int64)
        stride = len(rows[0])
        self.view = self.state[HEADER:].reshape(len(detectors), stride)[:, stride - 4:]
        """The boxes the compiled function writes (a view into :attr:`state`)."""

    def __call__(self, frame: np.ndarray) -> list[tuple[int, int, int, int] | None]:
        plane = frame.reshape(frame.shape[0], -1) if self.rgb else frame
        self.locate(plane, self.state)
        return [None if box[0] < 0 else tuple(box) for box in self.view.tolist()]


class CompiledTrack:
    """A :class:`pct_objects.detect.Track`'s view of the compiled perception's arrays: the
    same attributes (``rect``, ``x``, ``y``, ``vx``, ``vy``, ``box``), read when asked for, so
    that a step writes no Python objects."""

    __slots__ = ("name", "detector", "_box", "_mem")

    def __init__(self, name: str, detector: Detector, box: np.ndarray, mem: np.ndarray) -> None:
        self.name, self.detector, self._box, self._mem = name, detector, box, mem

    @property
    def rect(self) -> tuple[int, int, int, int] | None:
        box = self._box.tolist()
        return None if box[0] < 0 else tuple(box)

    x = property(lambda self: float(self._mem[1]))
    y = property(lambda self: float(self._mem[2]))
    vx = property(lambda self: float(self._mem[3]))
    vy = property(lambda self: float(self._mem[4]))

    @property
    def box(self):  # noqa: ANN201 - pct_perception.Box | None
        from pct_objects.detect import Track

        return Track.box.fget(self)  # type: ignore[union-attr]


class CompiledPerception:
    """The whole per-frame work of an ``objects`` perceiver compiled (``detector: numba``): the
    boxes (:class:`CompiledFinder`), then every object's track and the player's and target's
    signals (:func:`pct_objects._kernel.track`) into one float array, in one call per frame
    (two, and the ``split_wider`` objects' parts in Python between them, in a frame where an
    object needs splitting).

    ``perceive`` then copies that array into the signals dict; the numbers are the ones the
    Python bookkeeping (:class:`pct_objects.detect.Track`, ``ObjectsPerceiver.perceive``)
    computes from the same boxes, with the same floating-point operations in the same order.
    """

    def __init__(self, detectors: list[Detector], names: list[str], keys: list[str],
                 obs_shape: tuple[int, ...], *, max_jumps: list[float], velocity_steps: int,
                 velocity_frames: int = 1, axis_x: bool, player: int, target: int, line: float | None,
                 target_before: bool, walls: tuple[float, float]) -> None:
        self.finder = finder = CompiledFinder(detectors, obs_shape)  # (numba missing: one line)
        from pct_objects import _kernel

        self._ring = _kernel.PER_TRACK
        self.detectors = detectors
        cap = velocity_steps + 1
        per = _kernel.PER_TRACK + 2 * cap
        out = _kernel.MEM_HEADER + per * len(detectors)
        # One int64 array for the boxes' state and, after it, these floats (one array argument
        # per call, the kernel viewing its tail as float64)
        state = finder.state
        buf = np.zeros(len(state) + out + len(keys), dtype=np.int64)
        buf[:len(state)] = state
        finder.state = self.buf = buf
        finder.view = buf[_kernel.HEADER:len(state)].reshape(len(detectors), -1)[:, -4:]
        self.mem = mem = buf[len(state):].view(np.float64)
        mem[:_kernel.MEM_HEADER] = [len(detectors), cap, axis_x, player, target,
                                    math.nan if line is None else line, target_before,
                                    walls[0], walls[1], 0.0, 0.0, 0.0, out, velocity_frames]
        self.tracks_mem = [mem[_kernel.MEM_HEADER + i * per:_kernel.MEM_HEADER + (i + 1) * per]
                           for i in range(len(detectors))]
        for t, jump, det, name in zip(self.tracks_mem, max_jumps, detectors, names):
            t[0] = jump
            if det.split_wider is not None:
                t[7], t[8] = det.split_wider, det.max_size or 0
            extent = f"{name}_w"
            t[9] = keys.index(extent) if extent in keys else -1
        self.extents = [(det, int(t[9])) for det, t in zip(detectors, self.tracks_mem) if t[9] >= 0]
        """The objects with ``extent: true`` and where their six signals start."""
        self.tracks = [CompiledTrack(name, det, finder.view[i], self.tracks_mem[i])
                       for i, (name, det) in enumerate(zip(names, detectors))]
        self.signals_view = mem[out:]
        self.keys = tuple(keys)
        self.target = target
        self.target_pos = out + 6 * len(detectors) + 2 if target >= 0 else None
        self.split = [(i, d) for i, d in enumerate(detectors) if d.split_wider is not None]
        self._track = _kernel.track
        self._both = _kernel.locate_and_track
        self.rgb = finder.rgb

    def reset(self) -> None:
        """Forget every object's history (the positions go back to their regions' centres)."""
        for det, t in zip(self.detectors, self.tracks_mem):
            det.reset()
            t[1] = (det.left + det.right - 1) / 2.0
            t[2] = (det.top + det.bottom - 1) / 2.0
            t[3:7] = 0.0
            t[self._ring:] = 0.0
        for det, e in self.extents:  # no box yet: 0 wide, at the region's centre
            x, y = (det.left + det.right - 1) / 2.0, (det.top + det.bottom - 1) / 2.0
            self.signals_view[e:e + 6] = 0.0, 0.0, x, x, y, y
        self.finder.view[:] = -1
        self.mem[9:12] = 0.0
        if self.target_pos is not None:
            self.mem[self.target_pos] = math.nan

    @property
    def crossing(self) -> tuple[float, float] | None:
        mem = self.mem
        if not mem[9]:
            return None
        where, line = float(mem[10]), float(mem[11])
        return (where, line) if mem[2] else (line, where)

    def run(self, frame: np.ndarray) -> list[float]:
        """The frame's signal values, in the order of :attr:`keys`."""
        plane = frame.reshape(frame.shape[0], -1) if self.rgb else frame
        if self._both(plane, self.buf):
            return self.signals_view.tolist()
        return self._split_then_track(frame)

    def _split_then_track(self, frame: np.ndarray) -> list[float]:
        """After a call that stopped at an object to split: split in Python, then track."""
        view = self.finder.view  # the boxes as locate left them
        for i, det in self.split:
            box = view[i].tolist()
            rect = det.finish(None if box[0] < 0 else tuple(box), frame)
            view[i] = rect if rect is not None else (-1, -1, -1, -1)
        self._track(self.buf)
        return self.signals_view.tolist()

    def perceive_function(self, owner: Any) -> Any:
        """``perceive(frame)`` for ``owner`` (an ``ObjectsPerceiver``): :meth:`run` written into
        ``owner.signals``, with everything it reads bound once (the per-step call)."""
        both, buf, view, keys, rest = (self._both, self.buf, self.signals_view, self.keys,
                                       self._split_then_track)
        if self.rgb:
            def perceive_rgb(frame: np.ndarray) -> dict[str, float]:
                s = owner.signals
                s.update(zip(keys, view.tolist() if both(frame.reshape(frame.shape[0], -1), buf)
                             else rest(frame)))
                return s
            return perceive_rgb

        def perceive(frame: np.ndarray) -> dict[str, float]:
            s = owner.signals
            s.update(zip(keys, view.tolist() if both(frame, buf) else rest(frame)))
            return s
        return perceive

    def values_function(self) -> Any:
        """``perceive_values(frame)``: :meth:`run`, the signal values in the order of
        :attr:`keys` (a new list each call), with everything it reads bound once."""
        both, buf, view, rest = self._both, self.buf, self.signals_view, self._split_then_track
        if self.rgb:
            def perceive_values_rgb(frame: np.ndarray) -> list[float]:
                return (view.tolist() if both(frame.reshape(frame.shape[0], -1), buf)
                        else rest(frame))
            return perceive_values_rgb

        def perceive_values(frame: np.ndarray) -> list[float]:
            return view.tolist() if both(frame, buf) else rest(frame)
        return perceive_values
