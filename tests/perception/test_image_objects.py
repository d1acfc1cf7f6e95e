"""Regions, binarisation, byte planes, boxes and cell grids on synthetic images."""

import numpy as np
import pytest

from pct_perception.grid import cell_fill, expand_cells, filled_cells
from pct_perception.image import (
    Region,
    binarise,
    byte_plane,
    crop,
    nonzero_rect,
    to_gray,
)
from pct_perception.objects import Box, SizeFilter, bounding_box, find_objects, nearest


def test_region_is_validated_and_half_open():
    r = Region(10, 20, 5, 9)
    assert (r.height, r.width) == (10, 4)
    assert r.contains(5, 10) and not r.contains(9, 10) and not r.contains(5, 20)
    for bad in [(5, 5, 0, 1), (0, 1, 3, 2), (-1, 4, 0, 1)]:
        with pytest.raises(ValueError):
            Region(*bad)
    with pytest.raises(TypeError):
        Region(0, 1.5, 0, 1)  # type: ignore[arg-type]
    with pytest.raises(ValueError):
        Region(0, 300, 0, 10).check_fits((210, 160))


def test_region_intersection():
    assert Region(0, 10, 0, 10).intersect(Region(5, 20, 8, 12)) == Region(5, 10, 8, 10)
    assert Region(0, 10, 0, 10).intersect(Region(10, 20, 0, 10)) is None


def test_crop_is_a_view():
    frame = np.zeros((210, 160, 3), np.uint8)
    part = crop(frame, Region(100, 110, 20, 30))
    part[:] = 7
    assert part.shape == (10, 10, 3) and frame[105, 25, 1] == 7


def test_gray_and_binarise():
    rgb = np.zeros((4, 4, 3), np.uint8)
    rgb[1, 2] = (200, 72, 72)
    gray = to_gray(rgb)
    assert gray.shape == (4, 4) and gray[1, 2] > 0 and gray[0, 0] == 0
    assert to_gray(gray) is gray
    mask = binarise(rgb, 0)
    assert mask.dtype == np.uint8 and set(np.unique(mask)) == {0, 255} and mask[1, 2] == 255
    # Otsu separates a bright object from a non-black background.
    img = np.full((20, 20), 60, np.uint8)
    img[5:8, 5:7] = 200
    otsu = binarise(img, None)
    assert otsu[6, 6] == 255 and otsu[0, 0] == 0


def test_byte_plane_is_zero_copy_and_keeps_columns():
    rgb = np.zeros((210, 160, 3), np.uint8)
    rgb[50, 40] = (0, 0, 9)  # lit in the blue channel only
    plane, bpp = byte_plane(rgb)
    assert plane.shape == (210, 480) and bpp == 3 and np.shares_memory(plane, rgb)
    x, y, w, h = nonzero_rect(plane)
    assert (x // bpp, y) == (40, 50)
    gray = np.zeros((210, 160), np.uint8)
    assert byte_plane(gray) == (gray, 1)


def test_nonzero_rect_and_bounding_box():
    img = np.zeros((30, 40), np.uint8)
    assert nonzero_rect(img) is None and bounding_box(img) is None
    img[10:14, 20:22] = 255
    assert nonzero_rect(img) == (20, 10, 2, 4)
    box = bounding_box(img, offset=(8, 93))
    assert box == Box(28, 103, 2, 4)
    assert box.centroid == (28.5, 104.5)
    assert (box.right, box.bottom, box.area) == (29, 106, 8)


def test_find_objects_filters_by_size():
    img = np.zeros((50, 60), np.uint8)
    img[5:9, 10:12] = 255  # a ball, 2x4
    img[40:44, 20:36] = 255  # a paddle, 16x4
    img[20, 50] = 255  # a speck
    boxes = find_objects(img)
    assert sorted((b.w, b.h) for b in boxes) == [(1, 1), (2, 4), (16, 4)]
    balls = find_objects(img, SizeFilter(min_w=2, max_w=3, min_h=3, max_h=6), offset=(8, 32))
    assert balls == [Box(18, 37, 2, 4)]
    assert SizeFilter(min_area=10).accepts(Box(0, 0, 16, 4))
    assert not SizeFilter(max_area=10).accepts(Box(0, 0, 16, 4))


def test_nearest():
    boxes = [Box(0, 0, 2, 2), Box(50, 50, 2, 2)]
    assert nearest(boxes, 40, 45) == boxes[1]
    assert nearest([], 0, 0) is None


def test_cell_grid():
    img = np.zeros((12, 32), np.uint8)
    img[0:6, 0:8] = 1  # a whole brick
    img[6:10, 8:10] = 1  # a ball in an empty cell
    fill = cell_fill(img, 6, 8)
    assert fill.shape == (2, 4) and fill[0, 0] == 1.0 and 0 < fill[1, 1] < 0.5
    cells = filled_cells(img, 6, 8)
    assert cells.sum() == 1 and cells[0, 0]
    assert expand_cells(cells, 6, 8).shape == img.shape
    with pytest.raises(ValueError):
        cell_fill(img, 5, 8)
