"""The YAML parameters of the ``objects`` perception: named objects by colour and region."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator

NAME = r"^[A-Za-z][A-Za-z0-9]*$"
"""Object names: letters and digits (signal names are ``<name>_x`` etc.; no underscores)."""

Channel = Annotated[int, Field(ge=0, le=255)]
ColourValue = tuple[Channel, Channel, Channel] | Channel
"""``[r, g, b]`` for RGB frames, a gray level for grayscale frames."""

Pick = Literal["all", "nearest", "lowest", "highest", "leftmost", "rightmost", "largest"]
EDGE_PICKS = ("nearest", "lowest", "highest", "leftmost", "rightmost")
"""The picks that keep one of several objects by an edge: the ones ``band`` and ``split_wider``
apply to."""


class ObjectParams(BaseModel):
    """One object: the pixels of given colours (or not of them) inside a region."""

    model_config = ConfigDict(extra="forbid", frozen=True)
    colours: list[ColourValue] | None = Field(
        None, min_length=1, description="the object's colours: [r, g, b] (or gray levels)")
    not_colours: list[ColourValue] | None = Field(
        None, min_length=1, description="or: every pixel that is none of these colours "
        "(e.g. the field's), e.g. falling things of many colours")
    rows: tuple[int, int] = Field((0, 210), description="rows searched, [top, bottom) half-open")
    columns: tuple[int, int] = Field((0, 160), description="columns searched, [left, right)")
    regions: list[tuple[int, int, int, int]] | None = Field(
        None, min_length=1, description="or only these rectangles [top, bottom, left, right) "
        "inside rows and columns, their union searched (rows and columns stay the bounding "
        "region: the pick's edges, the centre before the object is first seen)")
    exclude: list[tuple[int, int, int, int]] = Field(
        [], description="rectangles [top, bottom, left, right) never searched (e.g. Tennis's "
        "side lines, of the player's colour)")
    pick: Pick = Field("all", description="all: the box around every selected pixel (one "
                       "object); nearest: the one nearest the player's line (lowest when the "
                       "region is above the player, ...); lowest/highest/leftmost/rightmost; "
                       "largest: the connected blob of the most pixels (8-connected; ties: the "
                       "one whose first pixel, row by row, comes first)")
    band: int = Field(8, ge=1, description="picking one of several: the object's extent (px) "
                      "across the player's axis, the band kept beyond the picked edge")
    split_wider: int | None = Field(None, ge=1, description="picking one of several: when the "
                                    "band's box is wider than this along the player's axis, "
                                    "split it into connected objects and keep the one at the "
                                    "picked edge (the lowest part for lowest, and for nearest "
                                    "the part nearest the player's line, across its axis)")
    min_area: int | None = Field(None, ge=1, description="connected blobs (8-connected) of "
                                 "fewer pixels than this are not the object (background dots); "
                                 "the pick then looks at the blobs left")
    max_area: int | None = Field(None, ge=1, description="connected blobs of more pixels than "
                                 "this are not the object (a line of the object's colour)")
    max_size: int | None = Field(None, ge=1, description="a box larger than this (px, either "
                                 "side) is not this object (a screen flash): not seen this frame")
    extent: bool = Field(False, description="also the signals NAME_w, NAME_h (box width and "
                         "height, px) and NAME_left, NAME_right, NAME_top, NAME_bottom (its "
                         "first and last column and row, px), e.g. a skier's width tells its "
                         "heading")
    max_jump: float = Field(16.0, gt=0, description="a move farther than this (px) is a new "
                            "object: its velocity restarts")

    @model_validator(mode="after")
    def _one_key(self) -> ObjectParams:
        if (self.colours is None) == (self.not_colours is None):
            raise ValueError("give exactly one of colours, not_colours")
        for name, (low, high) in (("rows", self.rows), ("columns", self.columns)):
            if not 0 <= low < high:
                raise ValueError(f"{name} must be [low, high) with 0 <= low < high, got "
                                 f"[{low}, {high}]")
        for key in ("regions", "exclude"):
            for i, (r0, r1, c0, c1) in enumerate(getattr(self, key) or ()):
                if not (0 <= r0 < r1 and 0 <= c0 < c1):
                    raise ValueError(f"{key}[{i}] must be [top, bottom, left, right) with "
                                     f"0 <= top < bottom and 0 <= left < right, got "
                                     f"[{r0}, {r1}, {c0}, {c1}]")
                if key == "regions" and not (self.rows[0] <= r0 and r1 <= self.rows[1]
                                             and self.columns[0] <= c0 and c1 <= self.columns[1]):
                    raise ValueError(f"regions[{i}] [{r0}, {r1}, {c0}, {c1}] must lie inside "
                                     f"rows {list(self.rows)} and columns {list(self.columns)}")
        if (self.min_area is not None and self.max_area is not None
                and self.min_area > self.max_area):
            raise ValueError(f"min_area {self.min_area} is more than max_area {self.max_area}")
        for key in ("band", "split_wider"):
            if key in self.model_fields_set and self.pick not in EDGE_PICKS:
                raise ValueError(f"{key} applies only with pick {', '.join(EDGE_PICKS)} "
                                 f"(pick is {self.pick})")
        return self

    @property
    def masked(self) -> bool:
        """Is the region more than one rectangle (``regions``, ``exclude``)?"""
        return self.regions is not None or bool(self.exclude)

    @property
    def filtered(self) -> bool:
        """Are connected blobs looked at (a size filter or ``pick: largest``)?"""
        return self.min_area is not None or self.max_area is not None or self.pick == "largest"


class ObjectsParams(BaseModel):
    """Objects by colour and region, the player among them, and the object it must meet."""

    model_config = ConfigDict(extra="forbid", frozen=True)
    objects: dict[Annotated[str, Field(pattern=NAME)], ObjectParams] = Field(
        min_length=1, description="object name -> colour key and region")
    player: str | None = Field(None, description="the object the actions move (none: no "
                               "player_pos, player_v, target or pick: nearest; for a tree on "
                               "the objects' own signals)")
    axis: Literal["x", "y"] = Field("x", description="the axis the player moves along "
                                    "(x: a paddle at the bottom; y: a paddle at the side)")
    target: str | None = Field(None, description="the object the player must meet (a ball, "
                               "the lowest bomb): its crossing of the player's line is predicted")
    line: float | None = Field(None, description="the player's line (row for axis x, column "
                               "for y) where the target meets it (default: the player's edge "
                               "facing the target, as seen each frame)")
    walls: tuple[float, float] | None = Field(None, description="reflecting walls along the axis "
                                              "for the target's path (default: the target's "
                                              "region along the axis)")
    velocity_steps: int = Field(2, ge=1, le=16, description="velocities are displacements over "
                                "this many steps, per step (or per frame: velocity_unit)")
    velocity_unit: Literal["step", "frame"] = Field(
        "step", description="step: velocities in px per step and target_steps in steps; "
        "frame: px per emulator frame and target_steps in frames, the same numbers at "
        "frameskip 1 and 4, so one spec can be written for both (env.frameskips)")
    detector: Literal["numpy", "numba"] = Field(
        "numpy", description="numpy: OpenCV/numpy calls (no extra dependency); numba: the same "
        "boxes and signals from one compiled call per frame, several times cheaper at "
        "frameskip 1 (pip install 'pctagent[fast]')")

    @model_validator(mode="after")
    def _names_exist(self) -> ObjectsParams:
        names = sorted(self.objects)
        if self.player is None:
            if self.target is not None:
                raise ValueError("target needs a player (its crossing of the player's line is "
                                 f"predicted): give player (allowed: {', '.join(names)})")
            for name, spec in self.objects.items():
                if spec.pick == "nearest":
                    raise ValueError(f"objects.{name}.pick: nearest needs a player (allowed "
                                     "without one: all, lowest, highest, leftmost, rightmost, "
                                     "largest)")
            return self
        if self.player not in self.objects:
            raise ValueError(f"player {self.player!r} is not an object (allowed: {', '.join(names)})")
        if self.target is not None:
            if self.target not in self.objects:
                raise ValueError(f"target {self.target!r} is not an object "
                                 f"(allowed: {', '.join(names)})")
            if self.target == self.player:
                raise ValueError("target must be another object than the player")
        player = self.objects[self.player]
        cross = "rows" if self.axis == "x" else "columns"
        for name, spec in self.objects.items():
            if spec.pick != "nearest":
                continue
            if name == self.player:
                raise ValueError(f"objects.{name}.pick: nearest on the player itself has no "
                                 "meaning (allowed: all, lowest, highest, leftmost, rightmost, "
                                 "largest)")
            if sum(getattr(spec, cross)) == sum(getattr(player, cross)):
                sides = "lowest or highest" if cross == "rows" else "leftmost or rightmost"
                raise ValueError(f"objects.{name}.pick: nearest needs the object's {cross} "
                                 f"centred before or after the player's (they share a centre): "
                                 f"use {sides}")
        if self.walls is not None and not self.walls[0] < self.walls[1]:
            raise ValueError(f"walls must be [low, high] with low < high, got {list(self.walls)}")
        if self.target is not None and self.walls is None:
            # the default walls are the target region's first and last row/column on the axis
            key = "columns" if self.axis == "x" else "rows"
            low, high = getattr(self.objects[self.target], key)
            if high - low < 2:
                raise ValueError(f"the target {self.target!r} has {key} [{low}, {high}), one px "
                                 f"wide, so its path has no room between walls: widen {key} or "
                                 "give walls")
        return self
