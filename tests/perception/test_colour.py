"""Colour keys: the pixels of, or not of, given colours, on RGB and grayscale images."""

import numpy as np
import pytest

from pct_perception import ColourKey, colour_mask, pack_rgb
from pct_perception.objects import Box

FIELD = (82, 126, 45)


def field_with_objects() -> np.ndarray:
    frame = np.zeros((60, 80, 3), dtype=np.uint8)
    frame[:] = FIELD
    frame[10:14, 20:23] = (200, 72, 72)     # a red 3x4 object
    frame[40:42, 50:60] = (84, 92, 214)     # a blue 10x2 object
    frame[41, 70] = (82, 126, 46)           # one pixel off the field colour by one level
    return frame


def test_mask_selects_exactly_the_given_colours():
    frame = field_with_objects()
    mask = colour_mask(frame, [(200, 72, 72), (84, 92, 214)])
    assert mask.dtype == np.uint8 and set(np.unique(mask)) == {0, 255}
    assert (mask > 0).sum() == 12 + 20


def test_inverted_key_selects_everything_else_and_its_box_is_exact():
    frame = field_with_objects()
    key = ColourKey([FIELD], invert=True)
    assert (key.mask(frame) > 0).sum() == 12 + 20 + 1
    assert key.box(frame) == Box(20, 10, 51, 32)
    # the fast byte-plane path on a region (a view of the frame) with an offset
    region = frame[35:50, 45:65]
    assert key.box(region, offset=(45, 35)) == Box(50, 40, 10, 2)
    assert key.box(frame[0:5]) is None


def test_positive_key_box_and_gray_levels():
    frame = field_with_objects()
    assert ColourKey([(200, 72, 72)]).box(frame) == Box(20, 10, 3, 4)
    gray = np.full((60, 80), 104, dtype=np.uint8)
    gray[5:7, 8:9] = 73
    assert ColourKey([73]).box(gray) == Box(8, 5, 1, 2)
    assert ColourKey([104], invert=True).box(gray) == Box(8, 5, 1, 2)


def test_pack_rgb_orders_channels():
    image = np.array([[[1, 2, 3]]], dtype=np.uint8)
    assert pack_rgb(image)[0, 0] == (1 << 16) | (2 << 8) | 3


@pytest.mark.parametrize("colours, message", [
    ([], "at least one colour"),
    ([(300, 0, 0)], "each 0..255"),
    ([(1, 2)], "(r, g, b) or a gray level"),
    ([(1, 2, 3), 4], "mixing"),
])
def test_bad_colours_are_rejected_with_the_value(colours, message):
    with pytest.raises(ValueError, match=message.replace("(", r"\(").replace(")", r"\)")):
        ColourKey(colours)


def test_key_of_the_wrong_kind_for_the_image():
    with pytest.raises(ValueError, match="applied to an image of shape"):
        ColourKey([(1, 2, 3)]).mask(np.zeros((4, 4), dtype=np.uint8))


def test_select_writes_over_an_earlier_result_of_the_same_shape():
    rng = np.random.default_rng(0)
    for key, shape in ((ColourKey([7], invert=True), (6, 9)), (ColourKey([7]), (6, 9)),
                       (ColourKey([(1, 2, 3)], invert=True), (6, 9, 3))):
        first, second = (rng.integers(0, 9, size=shape, dtype=np.uint8) for _ in range(2))
        out, _ = key.select(first)
        again, bpp = key.select(second, out=out)
        assert again is out and np.array_equal(again, key.select(second)[0])
        other, _ = key.select(second[:3], out=out)  # another shape: a new array
        assert other is not out and np.array_equal(other, key.select(second[:3])[0])
