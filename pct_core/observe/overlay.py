"""Drawing annotations (boxes, points, lines) on an upscaled frame with OpenCV.

Everything here works on RGB ``uint8`` images; colours are ``(r, g, b)``.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Mapping

import cv2
import numpy as np

from pct_core.api import (
    CYAN,
    GREEN,
    MAGENTA,
    ORANGE,
    YELLOW,
    Annotation,
    BoxMark,
    Colour,
    LineMark,
    PointMark,
    colour_of,
)

FONT = cv2.FONT_HERSHEY_SIMPLEX
FONT_SCALE = 0.42
_TEXT_HEIGHT = 10


def put_text(image: np.ndarray, text: str, x: int, y: int, colour: Colour,
             scale: float = FONT_SCALE, shadow: bool = True) -> int:
    """Draw ``text`` with its baseline at ``y``; returns its width in pixels."""
    if shadow:
        cv2.putText(image, text, (x + 1, y + 1), FONT, scale, (0, 0, 0), 2, cv2.LINE_AA)
    cv2.putText(image, text, (x, y), FONT, scale, colour, 1, cv2.LINE_AA)
    return cv2.getTextSize(text, FONT, scale, 1)[0][0]


def text_width(text: str, scale: float = FONT_SCALE) -> int:
    return cv2.getTextSize(text, FONT, scale, 1)[0][0]


def _finite(*values: float) -> bool:
    return all(isinstance(v, (int, float)) and math.isfinite(v) for v in values)


def dashed_line(image: np.ndarray, p0: tuple[int, int], p1: tuple[int, int], colour: Colour,
                thickness: int = 1, dash: int = 8) -> None:
    """A dashed segment (OpenCV has none)."""
    length = math.hypot(p1[0] - p0[0], p1[1] - p0[1])
    if length < 1:
        return
    pieces = max(1, int(length // dash))
    for i in range(0, pieces, 2):
        a, b = i / pieces, min(1.0, (i + 1) / pieces)
        q0 = (round(p0[0] + (p1[0] - p0[0]) * a), round(p0[1] + (p1[1] - p0[1]) * a))
        q1 = (round(p0[0] + (p1[0] - p0[0]) * b), round(p0[1] + (p1[1] - p0[1]) * b))
        cv2.line(image, q0, q1, colour, thickness, cv2.LINE_AA)


def draw_annotations(image: np.ndarray, shapes: Iterable[Annotation], scale: int) -> None:
    """Draw ``shapes`` (frame-pixel coordinates) on ``image``, the frame upscaled ``scale``x.

    Shapes are drawn first, then their labels, each moved down until it overlaps no
    label placed before it.
    """
    labels: list[tuple[str, int, int, Colour]] = []
    for shape in shapes:
        colour = colour_of(shape)
        if isinstance(shape, BoxMark):
            if not _finite(shape.x, shape.y, shape.w, shape.h):
                continue
            x0, y0 = round(shape.x * scale) - 2, round(shape.y * scale) - 2
            x1 = round((shape.x + shape.w) * scale) + 1
            y1 = round((shape.y + shape.h) * scale) + 1
            cv2.rectangle(image, (x0, y0), (x1, y1), colour, 2, cv2.LINE_AA)
            if shape.label:
                ty = y0 - 4 if y0 - 4 > _TEXT_HEIGHT else y1 + _TEXT_HEIGHT + 4
                labels.append((shape.label, x0, ty, colour))
        elif isinstance(shape, PointMark):
            if not _finite(shape.x, shape.y):
                continue
            cx, cy = round((shape.x + 0.5) * scale), round((shape.y + 0.5) * scale)
            r = 7
            if shape.marker == "circle":
                cv2.circle(image, (cx, cy), r, colour, 2, cv2.LINE_AA)
            elif shape.marker == "diamond":
                pts = np.array([[cx, cy - r], [cx + r, cy], [cx, cy + r], [cx - r, cy]], np.int32)
                cv2.polylines(image, [pts], True, colour, 2, cv2.LINE_AA)
            else:
                cv2.line(image, (cx - r, cy - r), (cx + r, cy + r), colour, 2, cv2.LINE_AA)
                cv2.line(image, (cx - r, cy + r), (cx + r, cy - r), colour, 2, cv2.LINE_AA)
            if shape.label:
                ty = cy - r - 3 if cy - r - 3 > _TEXT_HEIGHT else cy + r + _TEXT_HEIGHT + 3
                labels.append((shape.label, cx + r + 2, ty, colour))
        elif isinstance(shape, LineMark):
            if not _finite(shape.x0, shape.y0, shape.x1, shape.y1):
                continue
            p0 = (round((shape.x0 + 0.5) * scale), round((shape.y0 + 0.5) * scale))
            p1 = (round((shape.x1 + 0.5) * scale), round((shape.y1 + 0.5) * scale))
            if shape.dashed:
                dashed_line(image, p0, p1, colour, 1)
            else:
                cv2.line(image, p0, p1, colour, 1, cv2.LINE_AA)
            if shape.label:
                # Label the end nearer the top of the picture, kept inside it.
                lx, ly = min((p0, p1), key=lambda p: p[1])
                labels.append((shape.label, lx + 4, max(_TEXT_HEIGHT + 2, ly + _TEXT_HEIGHT + 4),
                               colour))
    _place_labels(image, labels)


def _place_labels(image: np.ndarray, labels: list[tuple[str, int, int, Colour]]) -> None:
    height, width = image.shape[:2]
    placed: list[tuple[int, int, int, int]] = []
    step = _TEXT_HEIGHT + 4
    for text, x, y, colour in labels:
        w = text_width(text)
        x = max(2, min(x, width - w - 2))
        y = min(y, height - 3)
        for _ in range(12):
            box = (x - 2, y - _TEXT_HEIGHT - 2, x + w + 2, y + 3)
            if not any(box[0] < b[2] and b[0] < box[2] and box[1] < b[3] and b[1] < box[3]
                       for b in placed):
                break
            y = y + step if y + step < height - 3 else y - 3 * step
        placed.append((x - 2, y - _TEXT_HEIGHT - 2, x + w + 2, y + 3))
        put_text(image, text, x, y, colour)


def annotations_from_signals(signals: Mapping[str, float], width: int = 160,
                             height: int = 210) -> list[Annotation]:
    """Shapes from well-known signal names, for perceivers without ``annotations()``.

    ``ball_x`` + ``ball_y`` -> a circle labelled ``ball`` (unless ``ball_present``
    is 0); ``paddle_x`` (and ``paddle_y``) -> a circle, or with one coordinate a
    vertical (horizontal) line; ``landing_x`` -> a dashed vertical line;
    ``crossing_y`` -> a dashed horizontal line; ``target_x`` / ``target_y`` (where
    the paddle is sent) -> dashed orange lines. Other signals draw nothing.
    """
    shapes: list[Annotation] = []
    get = signals.get
    right, bottom = width - 1, height - 1
    px, py = get("paddle_x"), get("paddle_y")
    if px is not None and py is not None:
        shapes.append(PointMark(px, py, "paddle", GREEN, "diamond"))
    elif px is not None:
        shapes.append(LineMark(px, 0, px, bottom, "paddle_x", GREEN))
    elif py is not None:
        shapes.append(LineMark(0, py, right, py, "paddle_y", GREEN))
    landing = get("landing_x")
    if landing is not None:
        shapes.append(LineMark(landing, 0, landing, bottom, "landing_x", MAGENTA, dashed=True))
    crossing = get("crossing_y")
    if crossing is not None:
        shapes.append(LineMark(0, crossing, right, crossing, "crossing_y", MAGENTA, dashed=True))
    tx, ty = get("target_x"), get("target_y")
    if tx is not None:
        shapes.append(LineMark(tx, 0, tx, bottom, "target_x", ORANGE, dashed=True))
    if ty is not None:
        shapes.append(LineMark(0, ty, right, ty, "target_y", ORANGE, dashed=True))
    bx, by = get("ball_x"), get("ball_y")
    if bx is not None and by is not None and get("ball_present", 1.0) > 0.5:
        shapes.append(PointMark(bx, by, "ball", YELLOW, "circle"))
    return shapes


AnnotationSource = Callable[[], list[Annotation]]


def annotation_source(perceiver: object, signals: Callable[[], Mapping[str, float]],
                      width: int = 160, height: int = 210) -> tuple[AnnotationSource, str]:
    """The perceiver's own ``annotations`` method if it has one, else the signal fallback.

    Returns the source and what it is (``"perceiver"`` or ``"signals"``).
    """
    method = getattr(perceiver, "annotations", None)
    if callable(method):
        return method, "perceiver"
    return (lambda: annotations_from_signals(signals(), width, height)), "signals"


__all__ = ["CYAN", "annotation_source", "annotations_from_signals", "dashed_line",
           "draw_annotations", "put_text", "text_width"]
