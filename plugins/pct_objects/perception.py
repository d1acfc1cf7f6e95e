"""The generic object perceiver: named objects by colour and region, configured in YAML.

Each object is found every frame by a :class:`~pct_perception.colour.ColourKey`
in its region (:class:`Detector`): the box around the selected pixels, or,
with ``pick``, the one of several nearest an edge (a band of ``band`` px kept
beyond the picked edge, optionally split into connected objects). Positions
are box centres; velocities are displacements over ``velocity_steps`` steps,
restarted when the object jumps (a new one) or is not seen.

One object is the player, moving along ``axis``; another may be the target
(the ball, the lowest bomb): where it will cross the player's line is
predicted with reflections off the walls
(:func:`pct_perception.trajectory.line_crossing`), which gives the generic
signals the four-level tree perceives (``distance``, ``player_v``).
"""

from __future__ import annotations

import math
from collections import deque

import numpy as np

from pct_core.api import LABEL_COLOURS, Annotation, Box as ShapeBox, EnvInfo, Point
from pct_objects.params import ObjectParams, ObjectsParams
from pct_perception import Box, ColourKey, find_objects, line_crossing, selection_box

PER_OBJECT = {
    "x": "centre column of {name} (px; the last seen value while absent)",
    "y": "centre row of {name} (px)",
    "vx": "horizontal velocity of {name} (px per step, + right)",
    "vy": "vertical velocity of {name} (px per step, + down)",
    "present": "1 while {name} is seen, else 0",
    "absent": "1 while {name} is not seen, else 0",
}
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
    signals.update(PLAYER)
    if params.target is not None:
        signals.update(TARGET)
    return signals


def documented_signals() -> dict[str, str]:
    """The signal patterns, for ``pct plugins`` (names depend on the YAML's objects)."""
    signals = {f"<object>_{suffix}": text.format(name="the object")
               for suffix, text in PER_OBJECT.items()}
    signals.update(PLAYER)
    signals.update({name: text + " (with target)" for name, text in TARGET.items()})
    return signals


class Detector:
    """Finds one object's box in a frame: colour key, region, pick."""

    __slots__ = ("key", "top", "bottom", "left", "right", "pick", "band", "split_wider",
                 "max_size", "along_x")

    def __init__(self, spec: ObjectParams, pick: str, along_x: bool, shape: tuple[int, ...]) -> None:
        colours = spec.colours if spec.colours is not None else spec.not_colours
        self.key = ColourKey(colours or (), invert=spec.not_colours is not None)
        self.top, self.bottom = spec.rows[0], min(spec.rows[1], shape[0])
        self.left, self.right = spec.columns[0], min(spec.columns[1], shape[1])
        if self.top >= self.bottom or self.left >= self.right:
            raise ValueError(f"region rows {list(spec.rows)} columns {list(spec.columns)} lies "
                             f"outside the {shape[0]}x{shape[1]} frame")
        self.pick, self.band, self.split_wider = pick, spec.band, spec.split_wider
        self.max_size = spec.max_size
        self.along_x = along_x

    def find(self, frame: np.ndarray) -> Box | None:
        """The object's box in ``frame`` (frame coordinates), or ``None`` if not seen."""
        top, left = self.top, self.left
        region = frame[top:self.bottom, left:self.right]
        selection, bpp = self.key.select(region)
        box = selection_box(selection, bpp, (left, top))
        if box is None:
            return None
        pick = self.pick
        if pick != "all":
            band = self.band
            if pick == "lowest":
                r0, r1, c0, c1 = max(box.y, box.bottom + 1 - band), box.bottom + 1, box.x, box.x + box.w
            elif pick == "highest":
                r0, r1, c0, c1 = box.y, min(box.bottom + 1, box.y + band), box.x, box.x + box.w
            elif pick == "rightmost":
                r0, r1, c0, c1 = box.y, box.y + box.h, max(box.x, box.right + 1 - band), box.right + 1
            else:  # leftmost
                r0, r1, c0, c1 = box.y, box.y + box.h, box.x, min(box.right + 1, box.x + band)
            # the band, cut from the same selection (no second colour test)
            part = selection[r0 - top:r1 - top, (c0 - left) * bpp:(c1 - left) * bpp]
            box = selection_box(part, bpp, (c0, r0))
            if box is None:
                return None
            wide = self.split_wider
            if wide is not None and (box.w if self.along_x else box.h) > wide:
                box = self._nearest_part(frame[r0:r1, c0:c1], (c0, r0)) or box
        size = self.max_size
        if size is not None and (box.w > size or box.h > size):
            return None
        return box

    def _nearest_part(self, part: np.ndarray, offset: tuple[int, int]) -> Box | None:
        """The connected object of a band nearest the picked edge."""
        boxes = find_objects(self.key.mask(part), offset=offset)
        if not boxes:
            return None
        edge = {"lowest": lambda b: -b.bottom, "highest": lambda b: b.y,
                "rightmost": lambda b: -b.right, "leftmost": lambda b: b.x}[self.pick]
        return min(boxes, key=edge)


class Track:
    """One object's position, velocity and presence, and its signal names."""

    __slots__ = ("name", "detector", "max_jump", "history", "steps", "x", "y", "vx", "vy",
                 "box", "keys")

    def __init__(self, name: str, detector: Detector, max_jump: float, steps: int) -> None:
        self.name, self.detector, self.max_jump, self.steps = name, detector, max_jump, steps
        self.keys = tuple(f"{name}_{suffix}" for suffix in PER_OBJECT)
        self.history: deque[tuple[float, float]] = deque(maxlen=steps + 1)
        self.reset()

    def reset(self) -> None:
        self.history.clear()
        det = self.detector
        self.x = (det.left + det.right - 1) / 2.0
        self.y = (det.top + det.bottom - 1) / 2.0
        self.vx = self.vy = 0.0
        self.box: Box | None = None

    def update(self, frame: np.ndarray, signals: dict[str, float]) -> None:
        self.box = box = self.detector.find(frame)
        history = self.history
        if box is None:
            history.clear()
            self.vx = self.vy = 0.0
        else:
            x, y = box.x + (box.w - 1) / 2.0, box.y + (box.h - 1) / 2.0
            if history:
                px, py = history[-1]
                if abs(x - px) > self.max_jump or abs(y - py) > self.max_jump:
                    history.clear()
            history.append((x, y))
            n = len(history) - 1
            if n:
                x0, y0 = history[0]
                self.vx, self.vy = (x - x0) / n, (y - y0) / n
            else:
                self.vx = self.vy = 0.0
            self.x, self.y = x, y
        kx, ky, kvx, kvy, kp, ka = self.keys
        signals[kx], signals[ky], signals[kvx], signals[kvy] = self.x, self.y, self.vx, self.vy
        seen = box is not None
        signals[kp], signals[ka] = float(seen), float(not seen)


def _resolve_pick(spec: ObjectParams, player: ObjectParams, axis: str) -> str:
    """``nearest`` becomes the edge facing the player's region."""
    if spec.pick != "nearest":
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
        player_spec = params.objects[params.player]
        self.tracks = [Track(name, Detector(spec, _resolve_pick(spec, player_spec, params.axis),
                                            self.axis_x, env.obs_shape),
                             spec.max_jump, params.velocity_steps)
                       for name, spec in params.objects.items()]
        by_name = {t.name: t for t in self.tracks}
        self.player = by_name[params.player]
        self.target = by_name.get(params.target) if params.target is not None else None
        if self.target is not None:
            target_spec = params.objects[params.target]  # type: ignore[index]
            span = target_spec.columns if self.axis_x else target_spec.rows
            self.walls = params.walls or (float(span[0]), float(span[1] - 1))
            # Which side of the player the target comes from: its region's centre against the player's.
            if self.axis_x:
                self.target_before = sum(target_spec.rows) < sum(player_spec.rows)
            else:
                self.target_before = sum(target_spec.columns) < sum(player_spec.columns)
        self.signals: dict[str, float] = {}
        self.crossing: tuple[float, float] | None = None

    def reset(self, frame: np.ndarray) -> None:
        for track in self.tracks:
            track.reset()
        self.signals = {}
        self.crossing = None
        self.perceive(frame)

    def _line(self) -> float:
        """The player's line: the param, or the player's edge facing the target."""
        line = self.params.line
        if line is not None:
            return line
        player = self.player
        box = player.box
        if box is None:
            return player.y if self.axis_x else player.x
        if self.axis_x:
            return float(box.y if self.target_before else box.bottom)
        return float(box.x if self.target_before else box.right)

    def perceive(self, frame: np.ndarray) -> dict[str, float]:
        s = self.signals
        for track in self.tracks:
            track.update(frame, s)
        player = self.player
        axis_x = self.axis_x
        pos = player.x if axis_x else player.y
        s["player_pos"] = pos
        s["player_v"] = player.vx if axis_x else player.vy
        target = self.target
        if target is not None:
            if target.box is not None:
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
                    self.crossing = ((crossing.position, line) if axis_x
                                     else (line, crossing.position))
                else:
                    s["target_pos"], s["target_steps"] = now, 0.0
                    self.crossing = None
                s["target_present"] = 1.0
            else:
                s.setdefault("target_pos", pos)
                s["target_steps"], s["target_present"] = 0.0, 0.0
                self.crossing = None
            s["distance"] = pos - s["target_pos"]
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
