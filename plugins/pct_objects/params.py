"""The YAML parameters of the ``objects`` perception: named objects by colour and region."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator

NAME = r"^[A-Za-z][A-Za-z0-9]*$"
"""Object names: letters and digits (signal names are ``<name>_x`` etc.; no underscores)."""

Channel = Annotated[int, Field(ge=0, le=255)]
ColourValue = tuple[Channel, Channel, Channel] | Channel
"""``[r, g, b]`` for RGB frames, a gray level for grayscale frames."""

Pick = Literal["all", "nearest", "lowest", "highest", "leftmost", "rightmost"]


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
    pick: Pick = Field("all", description="all: the box around every selected pixel (one "
                       "object); nearest: the one nearest the player's line (lowest when the "
                       "region is above the player, ...); lowest/highest/leftmost/rightmost")
    band: int = Field(8, ge=1, description="picking one of several: the object's extent (px) "
                      "across the player's axis, the band kept beyond the picked edge")
    split_wider: int | None = Field(None, ge=1, description="picking one of several: when the "
                                    "band's box is wider than this along the player's axis, "
                                    "split it into connected objects and keep the nearest one")
    max_size: int | None = Field(None, ge=1, description="a box larger than this (px, either "
                                 "side) is not this object (a screen flash): not seen this frame")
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
        return self


class ObjectsParams(BaseModel):
    """Objects by colour and region, the player among them, and the object it must meet."""

    model_config = ConfigDict(extra="forbid", frozen=True)
    objects: dict[Annotated[str, Field(pattern=NAME)], ObjectParams] = Field(
        min_length=1, description="object name -> colour key and region")
    player: str = Field(description="the object the actions move")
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
        if self.player not in self.objects:
            raise ValueError(f"player {self.player!r} is not an object (allowed: {', '.join(names)})")
        if self.target is not None:
            if self.target not in self.objects:
                raise ValueError(f"target {self.target!r} is not an object "
                                 f"(allowed: {', '.join(names)})")
            if self.target == self.player:
                raise ValueError("target must be another object than the player")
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
