"""Colour keys: select the pixels of, or not of, given colours.

:mod:`pct_perception.image`'s binarisation assumes a dark (or
brightness-separable) background. Many games draw on a coloured field
instead (Kaboom!'s green, Lost Luggage's sand), and objects are told apart by
their exact palette colour: the Atari draws every object in one of 128 exact
RGB values, so "is this pixel one of these colours" is an exact test.

:class:`ColourKey` is built once (from YAML parameters, say) and applied per
frame. Colours are ``(r, g, b)`` triples for RGB frames, or single gray levels
(0..255) for grayscale frames. Two ways to apply it:

* :meth:`ColourKey.mask` - a 0/255 ``uint8`` mask of the selected pixels
  (``cv2.inRange`` per colour, or a compare for gray levels);
* :meth:`ColourKey.box` - only the bounding box of the selected pixels. For
  the common "anything that is not the background" key of an RGB frame this
  skips the pixel mask: the region is viewed as bytes (as in
  :func:`pct_perception.image.byte_plane`), each byte is compared with the
  background's byte pattern and the box of the
  differing bytes is converted back to pixels, a few microseconds on a
  100 x 150 region.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence

import cv2
import numpy as np

from pct_perception.objects import Box

__all__ = ["Colour", "ColourKey", "colour_mask", "pack_rgb", "selection_box"]

Colour = tuple[int, int, int] | int
"""An ``(r, g, b)`` triple (RGB frames) or a gray level (grayscale frames), each 0..255."""


def _normalise(colour: Colour | Sequence[int]) -> tuple[int, ...]:
    values = (colour,) if isinstance(colour, (int, np.integer)) else tuple(colour)
    if len(values) not in (1, 3) or any(not 0 <= int(v) <= 255 for v in values):
        raise ValueError(f"a colour is (r, g, b) or a gray level, each 0..255; got {colour!r}")
    return tuple(int(v) for v in values)


def pack_rgb(image: np.ndarray) -> np.ndarray:
    """Pack an ``(H, W, 3)`` RGB image into ``(H, W)`` ``uint32`` values ``r << 16 | g << 8 | b``.

    For analysis (``np.unique`` of a frame's colours, ``np.isin`` against a
    palette), not for the per-frame hot path.
    """
    if image.ndim != 3 or image.shape[2] != 3:
        raise ValueError(f"expected an (H, W, 3) RGB image, got shape {image.shape}")
    rgb = image.astype(np.uint32)
    return (rgb[..., 0] << 16) | (rgb[..., 1] << 8) | rgb[..., 2]


class ColourKey:
    """Select pixels that are one of ``colours`` (or, with ``invert``, none of them).

    ``colours`` are all ``(r, g, b)`` triples (for RGB frames) or all gray
    levels (for grayscale frames); a frame of the other kind is an error.
    """

    __slots__ = ("colours", "invert", "channels", "_bounds", "_patterns", "_level", "_op", "_fast")

    def __init__(self, colours: Iterable[Colour | Sequence[int]], invert: bool = False) -> None:
        values = [_normalise(c) for c in colours]
        if not values:
            raise ValueError("a colour key needs at least one colour")
        sizes = {len(v) for v in values}
        if len(sizes) != 1:
            raise ValueError(f"mixing (r, g, b) colours and gray levels: {values}")
        self.colours: tuple[tuple[int, ...], ...] = tuple(values)
        self.invert = bool(invert)
        self.channels = sizes.pop()
        self._bounds = [np.array(v, dtype=np.uint8) for v in values]
        self._patterns: dict[tuple[int, int], np.ndarray] = {}
        single = len(values) == 1
        # fast paths: one gray level (a compare), or "not this one RGB colour" (bytes)
        self._level = float(values[0][0]) if single and self.channels == 1 else None
        self._op = cv2.CMP_NE if self.invert else cv2.CMP_EQ
        self._fast = single and self.invert and self.channels == 3

    def _check(self, image: np.ndarray) -> None:
        channels = 1 if image.ndim == 2 else image.shape[2]
        if channels != self.channels:
            kind = "gray levels" if self.channels == 1 else "(r, g, b) colours"
            raise ValueError(f"colour key of {kind} applied to an image of shape {image.shape}")

    def mask(self, image: np.ndarray) -> np.ndarray:
        """0/255 ``uint8`` mask, shape ``image.shape[:2]``, of the selected pixels."""
        self._check(image)
        mask = None
        for bound in self._bounds:
            one = cv2.inRange(image, bound, bound)
            mask = one if mask is None else cv2.bitwise_or(mask, one)
        assert mask is not None
        return cv2.bitwise_not(mask) if self.invert else mask

    def select(self, image: np.ndarray, out: np.ndarray | None = None) -> tuple[np.ndarray, int]:
        """The cheapest 2-D ``uint8`` image that is non-zero exactly at the selected pixels.

        Returns it with its bytes per pixel column: 1 (a pixel mask), or 3 for the
        "not this one RGB colour" key, whose array is the per-byte difference from
        the colour (pixel column ``x`` is array columns ``3x .. 3x+2``; slice rows
        and scaled columns of it freely, then take :func:`selection_box`).

        ``out``, the result of an earlier call on an image of the same shape, is
        written over instead of allocating a new array when the key allows it
        (applying a key to every frame); otherwise it is ignored.
        """
        if self._level is not None and image.ndim == 2:
            if out is not None and out.shape == image.shape:
                return cv2.compare(image, self._level, self._op, out), 1
            return cv2.compare(image, self._level, self._op), 1
        if self._fast and image.ndim == 3 and image.shape[2] == 3:
            h, w, bpp = image.shape
            plane = image.reshape(h, w * bpp)  # a view of a frame's region: no copy
            if out is not None and out.shape == plane.shape:
                return cv2.absdiff(plane, self._pattern(plane.shape), out), bpp
            return cv2.absdiff(plane, self._pattern(plane.shape)), bpp
        return self.mask(image), 1

    def box(self, image: np.ndarray, offset: tuple[int, int] = (0, 0)) -> Box | None:
        """Bounding box of the selected pixels (frame coordinates with ``offset``), or ``None``."""
        selection, bpp = self.select(image)
        return selection_box(selection, bpp, offset)

    def _pattern(self, shape: tuple[int, int]) -> np.ndarray:
        """The one colour's bytes tiled to a byte plane of ``shape`` (cached per shape)."""
        pattern = self._patterns.get(shape)
        if pattern is None:
            row = np.tile(self._bounds[0], shape[1] // self.channels)
            pattern = np.ascontiguousarray(np.broadcast_to(row, shape))
            self._patterns[shape] = pattern
        return pattern


def selection_box(selection: np.ndarray, bpp: int = 1,
                  offset: tuple[int, int] = (0, 0)) -> Box | None:
    """Box (pixels, frame coordinates with ``offset``) of the non-zero part of a :meth:`ColourKey.select` result."""
    x, y, w, h = cv2.boundingRect(selection)
    if w == 0:
        return None
    if bpp == 1:
        return Box(x + offset[0], y + offset[1], w, h)
    left, right = x // bpp, (x + w - 1) // bpp
    return Box(left + offset[0], y + offset[1], right - left + 1, h)


def colour_mask(image: np.ndarray, colours: Iterable[Colour | Sequence[int]],
                invert: bool = False) -> np.ndarray:
    """0/255 mask of the pixels of ``image`` that are one of ``colours`` (``invert``: none of them).

    A one-off convenience; build a :class:`ColourKey` once to apply the same key to every frame.
    """
    return ColourKey(colours, invert).mask(image)
