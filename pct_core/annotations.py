"""Deprecated alias of the overlay shapes in :mod:`pct_core.api` (kept for plugins written for 0.1)."""

from pct_core.api import (CYAN, GREEN, LABEL_COLOURS, MAGENTA, ORANGE, RED, WHITE, YELLOW,
                          AnnotatingPerceiver, Annotation, Box, BoxMark, Colour, Line, LineMark,
                          Point, PointMark, colour_of)

__all__ = ["CYAN", "GREEN", "LABEL_COLOURS", "MAGENTA", "ORANGE", "RED", "WHITE", "YELLOW",
           "AnnotatingPerceiver", "Annotation", "Box", "BoxMark", "Colour", "Line", "LineMark",
           "Point", "PointMark", "colour_of"]
