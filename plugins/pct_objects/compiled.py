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

def kernel() -> Any:
    """The compiled ``locate`` function (numba compiles it at its first call, or loads it from
    its on-disk cache; Python's import keeps the module, so this is cheap after the first)."""
    try:
        from pct_objects import _kernel
    except ImportError as exc:
        if exc.name != "numba":
            raise
        raise ImportError(INSTALL) from None
    return _kernel.locate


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
        rows = []
        for d in detectors:
            colours = [byte for colour in d.key.colours for byte in colour]
            colours += [0] * (most * channels - len(colours))
            max_size = (d.max_size or 0) if d.split_wider is None else 0
            rows.append([d.top, d.bottom, d.left, d.right, PICK_CODES[d.pick], d.band,
                         int(d.key.invert), max_size, len(d.key.colours), *colours, -1, -1, -1, -1])
        assert all(len(row) == FIELDS + most * channels + 4 for row in rows)
        self.state = np.array([len(detectors), channels, most]
                              + [v for row in rows for v in row], dtype=np.int64)
        stride = len(rows[0])
        self.view = self.state[HEADER:].reshape(len(detectors), stride)[:, stride - 4:]
        """The boxes the compiled function writes (a view into :attr:`state`)."""

    def __call__(self, frame: np.ndarray) -> list[tuple[int, int, int, int] | None]:
        plane = frame.reshape(frame.shape[0], -1) if self.rgb else frame
        self.locate(plane, self.state)
        return [None if box[0] < 0 else tuple(box) for box in self.view.tolist()]
