"""What a scripted run shows: colours, objects, the player and how it responds, what moves alone.

Game-agnostic and built on the same notions as the ``objects`` perception:

* **colours** - every distinct RGB colour with its gray level, pixel count and
  row/column extent (:func:`colour_table`);
* **objects** - connected components (8-connectivity,
  ``cv2.connectedComponentsWithStats``) of the pixels that are not the
  background colour (the most common one) and not scenery (pixels that never
  change), in every frame, linked from frame to frame into :class:`Track` s
  (nearest centre within a jump, similar size); an object's colours are those
  of its pixels (Kaboom!'s buckets are striped);
* **the player** - the track that moves while an action is pressed and rests
  otherwise (:func:`find_player`); its **response** to each action is the
  displacement per frame against frames pressed, the lag before the first
  visible move and the frames it keeps moving after the release
  (:class:`Response`): the bottom level's dynamics;
* **movers** - the other tracks that move (a ball, a bomb, an opponent).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import cv2
import numpy as np

from pct_core.explore.control import Control
from pct_core.explore.script import ScriptedRun, Window
from pct_perception.colour import pack_rgb
from pct_perception.objects import Box

MAX_JUMP = 20.0
"""A component farther than this (px) from a track's last position starts a new track."""
MAX_COMPONENTS = 60
"""A frame with more blobs than this (a flash, a texture) is not tracked."""


def unpack(value: int) -> tuple[int, int, int]:
    return (value >> 16) & 255, (value >> 8) & 255, value & 255


@dataclass(frozen=True)
class ColourInfo:
    rgb: tuple[int, int, int]
    gray: int
    gray_shared: bool
    """Whether another colour of the run has the same gray level (grayscale frames cannot tell them apart)."""
    pixels_per_frame: float
    frames: int
    rows: tuple[int, int]
    columns: tuple[int, int]


def colour_table(run: ScriptedRun, every: int = 2) -> list[ColourInfo]:
    """Every colour of the run (frames sampled ``every`` frames), most pixels first."""
    rgb, gray = run.rgb[::every], run.gray[::every]
    packed = pack_rgb(rgb.reshape(-1, rgb.shape[2], 3)).reshape(rgb.shape[:3])
    values, first, counts = np.unique(packed, return_index=True, return_counts=True)
    levels = gray.reshape(-1)[first]
    shared = {int(g): int(n) for g, n in zip(*np.unique(levels, return_counts=True))}
    table = []
    for value, level, count in zip(values.tolist(), levels.tolist(), counts.tolist()):
        mask = packed == value
        present = mask.any(axis=(1, 2))
        rows = np.flatnonzero(mask.any(axis=(0, 2)))
        cols = np.flatnonzero(mask.any(axis=(0, 1)))
        table.append(ColourInfo(unpack(value), int(level), shared[int(level)] > 1,
                                count / len(packed), int(present.sum()) * every,
                                (int(rows[0]), int(rows[-1])), (int(cols[0]), int(cols[-1]))))
    table.sort(key=lambda c: -c.pixels_per_frame)
    return table


@dataclass(frozen=True, slots=True)
class Component(Box):
    """One connected blob of changing, non-background pixels in one frame (a box, and more)."""

    frame: int
    pixels: int
    colours: tuple[tuple[int, int], ...]
    """``(packed colour, pixel count)`` of its pixels, most first."""


@dataclass
class Track:
    """One object followed over frames: a blob linked frame to frame (nearest centre, similar size)."""

    id: int
    parts: dict[int, Component] = field(default_factory=dict)
    """Its blob in each frame it was seen, added in frame order."""

    @property
    def last_frame(self) -> int:
        return next(reversed(self.parts))

    @property
    def last(self) -> Component:
        return self.parts[self.last_frame]

    def colour_counts(self) -> dict[tuple[int, int, int], int]:
        """Its colours with their pixel counts over all frames, most first."""
        counts: dict[int, int] = {}
        for part in self.parts.values():
            for value, n in part.colours:
                counts[value] = counts.get(value, 0) + n
        return {unpack(v): n for v, n in sorted(counts.items(), key=lambda kv: -kv[1])}

    @property
    def colour(self) -> tuple[int, int, int]:
        """Its most common colour."""
        return next(iter(self.colour_counts()))

    def colours(self, share: float = 0.05) -> list[tuple[int, int, int]]:
        """Its colours that make up at least ``share`` of its pixels."""
        counts = self.colour_counts()
        total = sum(counts.values())
        return [c for c, n in counts.items() if n >= share * total]

    def position(self, frame: int, axis: str) -> float | None:
        part = self.parts.get(frame)
        if part is None:
            return None
        return part.cx if axis == "x" else part.cy

    def rows(self) -> tuple[int, int]:
        return (min(p.y for p in self.parts.values()),
                max(p.y + p.h - 1 for p in self.parts.values()))

    def columns(self) -> tuple[int, int]:
        return (min(p.x for p in self.parts.values()),
                max(p.x + p.w - 1 for p in self.parts.values()))

    def size(self) -> tuple[int, int]:
        """Median width and height."""
        return (int(np.median([p.w for p in self.parts.values()])),
                int(np.median([p.h for p in self.parts.values()])))

    def path_length(self, frames: range | None = None) -> float:
        """Sum of the frame-to-frame moves of its centre (both axes), over ``frames``."""
        keys = sorted(self.parts) if frames is None else [f for f in frames if f in self.parts]
        total = 0.0
        for a, b in zip(keys, keys[1:]):
            if b == a + 1:
                pa, pb = self.parts[a], self.parts[b]
                total += abs(pb.cx - pa.cx) + abs(pb.cy - pa.cy)
        return total


SCENERY = 0.97
"""A pixel with the same colour as in the last frame in at least this share of frames is scenery."""


def changing_mask(run: ScriptedRun, background: int) -> np.ndarray:
    """``(H, W)`` bool: pixels that are not scenery (walls, the field's borders).

    Scenery is a pixel that keeps one colour other than the background in
    nearly every frame (not strictly every: some games draw their first frames
    differently); the player and the objects move and leave their pixels
    more often than that.
    """
    last = run.rgb[-1]
    # channel by channel: an ``.all(axis=3)`` over the 3 channels is a slow reduction
    unchanged = run.rgb[..., 0] == last[..., 0]
    for channel in (1, 2):
        unchanged &= run.rgb[..., channel] == last[..., channel]
    same = np.count_nonzero(unchanged, axis=0) / len(run.rgb)
    return (same < SCENERY) | (pack_rgb(last) == background)


def frame_components(packed: np.ndarray, frame: int, foreground: np.ndarray) -> list[Component]:
    """The blobs (8-connected) of the ``foreground`` pixels of one frame, with their colours."""
    n, labels, stats, _ = cv2.connectedComponentsWithStats(foreground.astype(np.uint8),
                                                           connectivity=8)
    if n - 1 > MAX_COMPONENTS:
        return []
    parts = []
    for i in range(1, n):
        x, y, w, h, area = (int(v) for v in stats[i])
        window = packed[y:y + h, x:x + w][labels[y:y + h, x:x + w] == i]
        values, counts = np.unique(window, return_counts=True)
        order = np.argsort(-counts)
        parts.append(Component(x, y, w, h, frame, area,
                               tuple((int(values[j]), int(counts[j])) for j in order)))
    return parts


def _similar(a: Component, b: Component) -> bool:
    return abs(a.w - b.w) <= max(4, a.w // 2) and abs(a.h - b.h) <= max(4, a.h // 2)


def track_objects(run: ScriptedRun, background: int) -> list[Track]:
    """Link every frame's blobs of changing, non-background pixels into tracks."""
    changing = changing_mask(run, background)
    tracks: list[Track] = []
    active: list[Track] = []
    born: list[Track] = []
    for index, frame in enumerate(run.rgb):
        packed = pack_rgb(frame)
        parts = frame_components(packed, index, (packed != background) & changing)
        taken: set[int] = set()
        for part in sorted(parts, key=lambda p: -p.pixels):
            best, best_d = None, MAX_JUMP
            for track in active:
                last = track.last
                # similar size, or (clipped at an edge, merged) the same main colour
                if track.id in taken or not (_similar(last, part)
                                             or last.colours[0][0] == part.colours[0][0]):
                    continue
                d = abs(last.cx - part.cx) + abs(last.cy - part.cy)
                if d <= best_d:
                    best, best_d = track, d
            if best is None:
                best = Track(len(tracks))
                tracks.append(best)
                born.append(best)
            best.parts[index] = part
            taken.add(best.id)
        # a track left out here is never active again: only active tracks gain parts
        active = [t for t in active + born if index - t.last_frame <= 2]
        born = []
    return tracks


@dataclass(frozen=True)
class Response:
    """How the player responds to one action, along one axis."""

    action: str
    axis: str
    displacement: float
    """Position at the end of the release minus position before the first press (px)."""
    per_frame: tuple[float, ...]
    """Move in each frame since the first press (press frames, then release frames)."""
    speed: float
    """Top speed while pressed: the largest mean |move| over 4 consecutive press frames (px per frame)."""
    onset_lag: int
    """Frames between the first press and the first visible move (0: the very next frame)."""
    release_lag: int
    """Frames it kept moving after the release."""

    @property
    def direction(self) -> int:
        return int(np.sign(self.displacement))


def _moves(track: Track, window: Window, axis: str) -> list[float] | None:
    """Its move in each frame of the window (0 where it was not seen), or ``None`` if not seen
    before the first press or at the end of the release."""
    positions = [track.position(f, axis) for f in range(window.start - 1, window.end)]
    if positions[0] is None or positions[-1] is None:
        return None
    moves, last = [], positions[0]
    for p in positions[1:]:
        if p is None:
            moves.append(0.0)
        else:
            moves.append(p - last)
            last = p
    return moves


def response(track: Track, window: Window, axis: str) -> Response | None:
    """The track's response to one press-and-release window, or ``None`` if it was not seen throughout."""
    moves = _moves(track, window, axis)
    if moves is None:
        return None
    press, release = moves[:window.press], moves[window.press:]
    runs = [sum(abs(m) for m in press[i:i + 4]) / len(press[i:i + 4])
            for i in range(max(1, len(press) - 3))]
    onset = next((i for i, m in enumerate(moves) if abs(m) > 0), len(moves))
    last = max((i for i, m in enumerate(release) if abs(m) > 0), default=-1)
    return Response(window.action, axis, float(sum(moves)), tuple(moves),
                    max(runs), onset, last + 1)


@dataclass(frozen=True)
class Player:
    track: Track
    """Its track in the scripted run."""
    axis: str
    responses: tuple[Response, ...]
    """Responses to the actions that move it (non-zero displacement), in the game's action order."""
    others: tuple[Track, ...]
    """Other tracks of the same colour that move with it (e.g. a stack of buckets)."""

    @property
    def colour(self) -> tuple[int, int, int]:
        return self.track.colour

    def colours(self) -> list[tuple[int, int, int]]:
        """The colours of its tracks (each at least 5% of a track's pixels)."""
        found: list[tuple[int, int, int]] = []
        for t in (self.track, *self.others):
            found += [c for c in t.colours() if c not in found]
        return found

    def rows(self) -> tuple[int, int]:
        spans = [t.rows() for t in (self.track, *self.others)]
        return min(s[0] for s in spans), max(s[1] for s in spans)

    def columns(self) -> tuple[int, int]:
        spans = [t.columns() for t in (self.track, *self.others)]
        return min(s[0] for s in spans), max(s[1] for s in spans)

    def speed(self) -> float:
        """The largest per-frame speed over the actions (px per frame)."""
        return max((r.speed for r in self.responses), default=0.0)

    def action_for(self, direction: int) -> str | None:
        """The action moving it most purely in ``direction`` (+1 / -1) along its axis."""
        fits = [r for r in self.responses if r.direction == direction]
        # a plain move before one with FIRE (FIRE also swings a racket, throws a punch)
        return min(fits, key=lambda r: ("FIRE" in r.action, len(r.action))).action if fits else None


CONTROL_REACH = 24
"""A track within this many px of where the probes saw the controlled object can be it."""


def controlled_tracks(tracks: list[Track], control: Control) -> list[Track]:
    """The tracks of the controlled object's colours near where the probes saw it respond."""
    if not control.found or control.rows is None or control.columns is None:
        return []
    colours = set(control.colours)
    (r0, r1), (c0, c1) = control.rows, control.columns
    found = []
    for track in tracks:
        rows, cols = track.rows(), track.columns()
        if (set(track.colours()) & colours and rows[0] <= r1 + CONTROL_REACH
                and rows[1] >= r0 - CONTROL_REACH and cols[0] <= c1 + CONTROL_REACH
                and cols[1] >= c0 - CONTROL_REACH):
            found.append(track)
    return found


def colour_track(run: ScriptedRun, control: Control, ident: int) -> Track | None:
    """The controlled object followed by its colours near where the probes saw it: in each
    frame the largest blob of those colours (for an object that the scenery rule hid - a
    skier that stands still is "scenery" - or that the tracker cut into pieces)."""
    if control.rows is None or control.columns is None:
        return None
    height, width = run.rgb.shape[1:3]
    reach = CONTROL_REACH
    r0, r1 = max(0, control.rows[0] - reach), min(height, control.rows[1] + reach + 1)
    c0, c1 = max(0, control.columns[0] - reach), min(width, control.columns[1] + reach + 1)
    wanted = np.array([(r << 16) | (g << 8) | b for r, g, b in control.colours], dtype=np.uint32)
    track = Track(ident)
    for index, frame in enumerate(run.rgb):
        packed = np.zeros(frame.shape[:2], dtype=np.uint32)
        packed[r0:r1, c0:c1] = pack_rgb(frame[r0:r1, c0:c1])
        parts = frame_components(packed, index, np.isin(packed, wanted) & (packed > 0))
        if parts:
            track.parts[index] = max(parts, key=lambda p: p.pixels)
    return track if len(track.parts) >= 2 else None


def find_player(run: ScriptedRun, tracks: list[Track],
                control: Control | None = None) -> Player | None:
    """The track that moves most while actions are pressed, relative to its motion at rest.

    At rest: during the no-ops, and in the second half of every release. With the
    controllability probes' verdict (``control``) only the tracks of the controlled object
    are candidates, on the axis the presses moved it along; without one (or when no track
    fits it) every track is.
    """
    best: tuple[float, Track, str] | None = None
    rests = [range(1, run.noops + 1)] + [range(w.start + w.press + w.release // 2, w.end)
                                          for w in run.windows]
    candidates = controlled_tracks(tracks, control) if control is not None else []
    if control is not None and control.found and (
            not candidates or max(len(t.parts) for t in candidates) < len(run.rgb) // 2):
        own = colour_track(run, control, len(tracks))
        if own is not None:
            tracks.append(own)
            candidates = [own]
    if candidates:  # a blob seen in a few frames only is a piece, not the player
        longest = max(len(t.parts) for t in candidates)
        candidates = [t for t in candidates if len(t.parts) * 4 >= longest]
    axes = (control.axis,) if candidates and control is not None and control.axis else ("x", "y")
    least = 0.0 if candidates else 2.0
    for track in candidates or tracks:
        alone = sum(track.path_length(rest) for rest in rests)
        for axis in axes:
            pressed = 0.0
            for window in run.windows:
                moves = _moves(track, window, axis)
                if moves is not None:
                    pressed += abs(sum(moves))
            score = pressed - 4.0 * alone
            if pressed >= least and (best is None or score > best[0]):
                best = (score, track, axis)
    if best is None:
        return None
    _, track, axis = best
    # with a verdict, "its colours" are those that responded (a boxer touching the other one
    # has both boxers' colours in its blob)
    colours = set(control.colours) if candidates and control is not None else set(track.colours())
    return on_axis(run, tracks, track, axis, colours)


def on_axis(run: ScriptedRun, tracks: list[Track], track: Track, axis: str,
            colours: set[tuple[int, int, int]]) -> Player:
    """The player ``track`` seen along ``axis``: its responses there, and the other tracks of
    ``colours`` that move with it."""
    responses = [r for w in run.windows if (r := response(track, w, axis)) is not None
                 and abs(r.displacement) >= 1.0]
    mine = {r.action: r.direction for r in responses}
    w, h = track.size()
    others = []
    for other in tracks:
        ow, oh = other.size()
        if other is track or not set(other.colours()) & colours or ow * oh * 4 < w * h:
            continue  # (a ball of the paddle's colour is no part of it)
        theirs = [response(other, w, axis) for w in run.windows]
        if any(r is not None and abs(r.displacement) >= 1.0 and mine.get(r.action) == r.direction
               for r in theirs):
            others.append(other)
    return Player(track, axis, tuple(responses), tuple(others))


@dataclass(frozen=True)
class Mover:
    """An object that moves by itself."""

    track: Track
    speed: float
    """Median frame-to-frame move of its centre (px per frame, both axes), while moving."""
    appeared_after: str | None
    """The last action that does not move the player (FIRE, say) pressed before the mover was
    first seen, if it was first seen after the no-ops: what launches it."""


def find_movers(run: ScriptedRun, tracks: list[Track], player: Player | None) -> list[Mover]:
    """Tracks other than the player's that move, fastest first."""
    mine = set() if player is None else {t.id for t in (player.track, *player.others)}
    moving_actions: set[str] = set()
    if player is not None:  # actions that move the player along either axis
        for window in run.windows:
            for axis in ("x", "y"):
                r = response(player.track, window, axis)
                if r is not None and abs(r.displacement) >= 1.0:
                    moving_actions.add(window.action)
    movers = []
    for track in tracks:
        if track.id in mine or len(track.parts) < 3 or track.path_length() < 3.0:
            continue
        keys = sorted(track.parts)
        moves = [abs(track.parts[b].cx - track.parts[a].cx) + abs(track.parts[b].cy - track.parts[a].cy)
                 for a, b in zip(keys, keys[1:]) if b == a + 1]
        moving = [m for m in moves if m > 0]
        first = keys[0]
        appeared = None
        if first > run.noops:
            before = [w.action for w in run.windows if w.start <= first and w.action not in moving_actions]
            appeared = before[-1] if before else None
        movers.append(Mover(track, float(np.median(moving)) if moving else 0.0, appeared))
    movers.sort(key=lambda m: (-len(m.track.parts) * m.speed))
    return movers


@dataclass(frozen=True)
class Exploration:
    run: ScriptedRun
    colours: list[ColourInfo]
    background: tuple[int, int, int]
    tracks: list[Track]
    player: Player | None
    movers: list[Mover]
    control: Control | None = None
    """The controllability probes' verdict (``None``: not probed)."""

    def static(self) -> list[Track]:
        moving = {m.track.id for m in self.movers}
        if self.player is not None:
            moving |= {t.id for t in (self.player.track, *self.player.others)}
        return [t for t in self.tracks if t.id not in moving and len(t.parts) > 2]


def explore(run: ScriptedRun, control: Control | None = None) -> Exploration:
    """Analyse a scripted run (with the controllability probes' verdict, if given)."""
    colours = colour_table(run)
    background = colours[0].rgb
    r, g, b = background
    tracks = track_objects(run, (r << 16) | (g << 8) | b)
    player = find_player(run, tracks, control)
    return Exploration(run, colours, background, tracks, player, find_movers(run, tracks, player),
                       control)
