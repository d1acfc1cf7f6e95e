"""Game-agnostic perception primitives for pixel-based PCT agents.

Small modules, one job each, every parameter an argument (so that a game
plugin can take them from YAML):

* :mod:`pct_perception.image` - regions, cropping, grayscale, binarisation,
  the zero-copy "byte plane" view of RGB frames;
* :mod:`pct_perception.colour` - colour keys: the pixels of, or not of, given
  RGB colours (or gray levels), for games drawn on a coloured field;
* :mod:`pct_perception.objects` - boxes of lit blobs (bounding box, contours);
* :mod:`pct_perception.grid` - which cells of an aligned wall are filled;
* :mod:`pct_perception.tracking` - one object's position/velocity over time;
* :mod:`pct_perception.trajectory` - where a moving point crosses a line,
  with reflections off two walls;
* :mod:`pct_perception.anchored` - motion along one axis at one of a few known
  speeds, fitted from an anchor (:class:`AnchoredAxis`);
* :mod:`pct_perception.paddle_response` - where a lagging, button-driven paddle
  will be over the next frames for a plan of presses, sticky actions included
  (:class:`PaddleResponse`).
"""

from pct_perception.anchored import AnchoredAxis
from pct_perception.colour import ColourKey, colour_mask, pack_rgb, selection_box
from pct_perception.grid import cell_fill, expand_cells, filled_cells
from pct_perception.image import Region, binarise, byte_plane, crop, nonzero_rect, to_gray
from pct_perception.objects import Box, SizeFilter, bounding_box, find_objects, nearest
from pct_perception.paddle_response import PaddleResponse
from pct_perception.tracking import AxisVelocity, ObjectTracker
from pct_perception.trajectory import (
    Crossing,
    advance,
    crossing_horizontal,
    crossing_vertical,
    line_crossing,
    reflect,
    steps_to_reach,
)

__all__ = [
    "AnchoredAxis",
    "AxisVelocity",
    "Box",
    "ColourKey",
    "Crossing",
    "ObjectTracker",
    "PaddleResponse",
    "Region",
    "SizeFilter",
    "advance",
    "binarise",
    "bounding_box",
    "byte_plane",
    "colour_mask",
    "cell_fill",
    "crop",
    "crossing_horizontal",
    "crossing_vertical",
    "expand_cells",
    "filled_cells",
    "find_objects",
    "line_crossing",
    "nearest",
    "nonzero_rect",
    "pack_rgb",
    "reflect",
    "selection_box",
    "steps_to_reach",
    "to_gray",
]
