"""The generic object perceiver: named objects by colour and region, configured in YAML.

Each object is found every frame by a :class:`~pct_perception.colour.ColourKey`
in its region (:class:`Detector`): the box around the selected pixels, or,
with ``pick``, the one of several nearest an edge (a band of ``band`` px kept
beyond the picked edge, optionally split into connected objects). With size
filters (``min_area``, ``max_area``), ``pick: largest``, or a region of several
rectangles (``regions``, ``exclude``) the pick is made on a mask of the region
(:meth:`pct_objects.detect.Detector.blobs`: the connected blobs kept, the pixels searched). With
``detector: numba`` the same boxes, and the same signals, come from one compiled
call per frame (:mod:`pct_objects.compiled`). Positions
are box centres (with ``extent: true`` the box's size and edges too);
velocities are displacements over ``velocity_steps`` steps, restarted when the
object jumps (a new one) or is not seen.

One object may be the player, moving along ``axis``; another may be the target
(the ball, the lowest bomb): where it will cross the player's line is
predicted with reflections off the walls
(:func:`pct_perception.trajectory.line_crossing`), which gives the generic
signals the four-level tree perceives (``distance``, ``player_v``).
"""

from __future__ import annotations

import math

import numpy as np

from pct_core.api import LABEL_COLOURS, Annotation, Box as ShapeBox, EnvInfo, Point
from pct_objects.detect import EXTENT, PER_OBJECT, Detector, Plane, Track, share_planes
from pct_objects.params import ObjectParams, ObjectsParams
from pct_perception import line_crossing

PLAYER = {
    "player_pos": "the player's position along its axis (px)",
    "player_v": "the player's velocity along its axis (px per step)",
}
TARGET = {
    "target_pos": "where the target will cross the player's line, along the axis (px; its "
                  "position now while it is not approaching, the last value while absent)",
    "target_steps": "steps until the target crosses the player's line (0 if not approaching)",
    "target_present": "1 while the target is seen, else 0",
    "distance": "player_pos - target_pos (px): what the top unit keeps at 0",
}

def signals_for(params: ObjectsParams) -> dict[str, str]:
    """The signals of a perceiver built from ``params``, in a stable order."""
    signals: dict[str, str] = {}
    for name in params.objects:
        for suffix, text in PER_OBJECT.items():
            signals[f"{name}_{suffix}"] = text.format(name=name)
    if params.player is not None:
        signals.update(PLAYER)
    if params.target is not None:
        signals.update(TARGET)
    for name, spec in params.objects.items():
        if spec.extent:
            for suffix, text in EXTENT.items():
                signals[f"{name}_{suffix}"] = text.format(name=name)
    return signals


def documented_signals() -> dict[str, str]:
    """The signal patterns, for ``pct plugins`` (names depend on the YAML's objects)."""
    signals = {f"<object>_{suffix}": text.format(name="the object")
               for suffix, text in PER_OBJECT.items()}
    signals.update({name: text + " (with player)" for name, text in PLAYER.items()})
    signals.update({name: text + " (with target)" for name, text in TARGET.items()})
    signals.update({f"<object>_{suffix}": text.format(name="the object") + " (with extent: true)"
                    for suffix, text in EXTENT.items()})
    return signals


def _resolve_pick(spec: ObjectParams, player: ObjectParams | None, axis: str) -> str:
    """``nearest`` becomes the edge facing the player's region (``ObjectsParams`` refuses it
    without a player)."""
    if spec.pick != "nearest" or player is None:
        return spec.pick
    if axis == "x":
        return "lowest" if sum(spec.rows) < sum(player.rows) else "highest"
    return "rightmost" if sum(spec.columns) < sum(player.columns) else "leftmost"


class ObjectsPerceiver:
    """Signals of every object, of the player along its axis, and of the target's crossing."""

    def __init__(self, params: ObjectsParams, env: EnvInfo) -> None:
        rgb = len(env.obs_shape) == 3
        for name, spec in params.objects.items():
            for colour in (spec.colours or spec.not_colours or ()):
                if isinstance(colour, int) == rgb:
                    want = "[r, g, b] colours" if rgb else "gray levels"
                    raise ValueError(f"object {name!r}: {env.obs_type} frames need {want}, "
                                     f"got {colour!r}")
        self.params = params
        self.axis_x = params.axis == "x"
        # velocity_unit frame: displacements per emulator frame, so one spec reads the same
        # speeds at frameskip 1 and 4 (and target_steps counts frames)
        frames = env.frameskip if params.velocity_unit == "frame" else 1
        player_spec = params.objects[params.player] if params.player is not None else None
        self.tracks = [Track(name, Detector(spec, _resolve_pick(spec, player_spec, params.axis),
                                            self.axis_x, env.obs_shape),
                             spec.max_jump, params.velocity_steps, frames, spec.extent)
                       for name, spec in params.objects.items()]
        self.extent_tracks = [t for t in self.tracks if t.extent_keys]
        detectors = [t.detector for t in self.tracks]
        names = [t.name for t in self.tracks]
        player_index = names.index(params.player) if params.player is not None else -1
        target_index = names.index(params.target) if params.target is not None else -1
        self.walls, self.target_before = (0.0, 1.0), False
        if target_index >= 0 and player_spec is not None:  # (a target needs a player)
            target_spec = params.objects[params.target]  # type: ignore[index]
            span = target_spec.columns if self.axis_x else target_spec.rows
            self.walls = params.walls or (float(span[0]), float(span[1] - 1))
            # Which side of the player the target comes from: its region's centre against the player's.
            if self.axis_x:
                self.target_before = sum(target_spec.rows) < sum(player_spec.rows)
            else:
                self.target_before = sum(target_spec.columns) < sum(player_spec.columns)
        self._compiled = None
        self.planes: list[Plane] = []
        if params.detector == "numba":
            from pct_objects.compiled import CompiledPerception

            # boxes, tracks and signals in one compiled call per frame (walls: low < high, as
            # ObjectsParams checks)
            self._compiled = CompiledPerception(
                detectors, names, list(signals_for(params)), env.obs_shape,
                max_jumps=[spec.max_jump for spec in params.objects.values()],
                velocity_steps=params.velocity_steps, velocity_frames=frames,
                axis_x=self.axis_x,
                player=player_index, target=target_index, line=params.line,
                target_before=self.target_before, walls=self.walls)
            self.tracks = self._compiled.tracks  # type: ignore[assignment]
            self.perceive = self._compiled.perceive_function(self)  # type: ignore[method-assign]
            # the values by position too (pct_core.api.PositionalPerceiver): the agent steps
            # through these, with no dict built per frame
            self.signal_order = self._compiled.keys
            self.perceive_values = self._compiled.values_function()
        else:
            self.planes = share_planes([d for d in detectors if not d.masked])
        self.player = self.tracks[player_index] if player_index >= 0 else None
        self.target = self.tracks[target_index] if target_index >= 0 else None
        self.signals: dict[str, float] = {}
        self._crossing: tuple[float, float] | None = None

    @property
    def crossing(self) -> tuple[float, float] | None:
        """Where the target will cross the player's line, ``(x, y)``, as last perceived."""
        if self._compiled is not None:
            return self._compiled.crossing
        return self._crossing

    def reset(self, frame: np.ndarray) -> None:
        if self._compiled is not None:
            self._compiled.reset()
        else:
            for track in self.tracks:
                track.reset()
        self.signals = {}
        self._crossing = None
        self.perceive(frame)

    def _line(self) -> float:
        """The player's line: the param, or the player's edge facing the target."""
        line = self.params.line
        if line is not None:
            return line
        player = self.player
        assert player is not None  # (a target needs a player)
        rect = player.rect
        if rect is None:
            return player.y if self.axis_x else player.x
        if self.axis_x:
            return float(rect[1] if self.target_before else rect[3])
        return float(rect[0] if self.target_before else rect[2])

    def _find_numpy(self, frame: np.ndarray) -> list[tuple[int, int, int, int] | None]:
        """Every object's box (the default detector: OpenCV calls per colour key and object)."""
        for plane in self.planes:
            plane.update(frame)
        return [track.detector.find(frame) for track in self.tracks]

    def perceive(self, frame: np.ndarray) -> dict[str, float]:
        # (with the compiled perception, CompiledPerception.perceive_function replaces this)
        s = self.signals
        for track, rect in zip(self.tracks, self._find_numpy(frame)):
            track.see(rect, s)
        player = self.player
        if player is None:  # (no player, no target)
            for track in self.extent_tracks:
                s.update(zip(track.extent_keys, track.extent))
            return s
        axis_x = self.axis_x
        pos = player.x if axis_x else player.y
        s["player_pos"] = pos
        s["player_v"] = player.vx if axis_x else player.vy
        target = self.target
        if target is not None:
            if target.rect is not None:
                line = self._line()
                lo, hi = self.walls
                if axis_x:
                    crossing = line_crossing(target.y, target.vy, line, target.x, target.vx, lo, hi)
                    now = target.x
                else:
                    crossing = line_crossing(target.x, target.vx, line, target.y, target.vy, lo, hi)
                    now = target.y
                if crossing is not None and math.isfinite(crossing.position):
                    s["target_pos"], s["target_steps"] = crossing.position, crossing.steps
                    self._crossing = ((crossing.position, line) if axis_x
                                     else (line, crossing.position))
                else:
                    s["target_pos"], s["target_steps"] = now, 0.0
                    self._crossing = None
                s["target_present"] = 1.0
            else:
                s.setdefault("target_pos", pos)
                s["target_steps"], s["target_present"] = 0.0, 0.0
                self._crossing = None
            s["distance"] = pos - s["target_pos"]
        for track in self.extent_tracks:
            s.update(zip(track.extent_keys, track.extent))
        return s

    def annotations(self) -> list[Annotation]:
        """Boxes of the objects seen, labelled with their names (the player in the paddle's
        colour, the target in the ball's), and the predicted crossing."""
        shapes: list[Annotation] = []
        for track in self.tracks:
            box = track.box
            if box is None:
                continue
            role = "paddle" if track is self.player else "ball" if track is self.target else ""
            shapes.append(ShapeBox(box.x, box.y, box.w, box.h, track.name,
                                   LABEL_COLOURS.get(role)))
        if self.crossing is not None:
            shapes.append(Point(self.crossing[0], self.crossing[1], "crossing"))
        return shapes
