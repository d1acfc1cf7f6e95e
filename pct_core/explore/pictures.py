"""Frames with a pixel grid, for reading off rows and columns by eye."""

from __future__ import annotations

from collections.abc import Iterable

import cv2
import numpy as np

from pct_core.explore.analysis import Component
from pct_core.paths import write_output

MARGIN = 28
"""Pixels (of the enlarged picture) left of and above the frame for the row and column numbers."""


def grid_picture(frame: np.ndarray, scale: int = 4, step: int = 10,
                 boxes: Iterable[tuple[Component, tuple[int, int, int], str]] = ()) -> np.ndarray:
    """The RGB ``frame`` enlarged ``scale`` times with a line every ``step`` px and numbered axes.

    Lines every ``5 * step`` px are brighter. ``boxes`` are drawn as
    rectangles of the given RGB colour with a label. Returns an RGB image.
    """
    h, w = frame.shape[:2]
    big = np.repeat(np.repeat(frame, scale, axis=0), scale, axis=1)
    out = np.zeros((h * scale + MARGIN, w * scale + MARGIN, 3), dtype=np.uint8)
    out[MARGIN:, MARGIN:] = big
    for i in range(0, max(h, w) + 1, step):
        strong = i % (5 * step) == 0
        colour = (255, 255, 255) if strong else (110, 110, 110)
        if i <= w:
            x = MARGIN + i * scale
            cv2.line(out, (x, MARGIN), (x, out.shape[0] - 1), colour, 1)
            if i % (2 * step) == 0:
                cv2.putText(out, str(i), (x - 8, 18), cv2.FONT_HERSHEY_SIMPLEX, 0.4,
                            (255, 255, 255), 1, cv2.LINE_AA)
        if i <= h:
            y = MARGIN + i * scale
            cv2.line(out, (MARGIN, y), (out.shape[1] - 1, y), colour, 1)
            if i % (2 * step) == 0:
                cv2.putText(out, str(i), (1, y + 4), cv2.FONT_HERSHEY_SIMPLEX, 0.35,
                            (255, 255, 255), 1, cv2.LINE_AA)
    for part, colour, label in boxes:
        x0, y0 = MARGIN + part.x * scale - 1, MARGIN + part.y * scale - 1
        x1, y1 = x0 + part.w * scale + 1, y0 + part.h * scale + 1
        cv2.rectangle(out, (x0, y0), (x1, y1), colour, 2)
        cv2.putText(out, label, (x0, max(10, y0 - 4)), cv2.FONT_HERSHEY_SIMPLEX, 0.45, colour, 1,
                    cv2.LINE_AA)
    return out


def write_png(path: str, rgb: np.ndarray) -> None:
    """Write an RGB image as PNG."""
    done, png = cv2.imencode(".png", cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))
    if not done:
        raise OSError(f"cannot encode {path} as PNG")
    write_output(path, png.tobytes())
