"""Which object the agent controls: what moves differently when an action is pressed.

"What moves" is not enough (a timer digit, a scrolling flag, the opponent all
move by themselves), so each probe compares two runs from one emulator state
(``ale.cloneState()`` / ``restoreState()``, frameskip 1, no sticky actions):
a **baseline** with no press and the **same start with one action held**.
Pixels that differ between the two at the same frame were changed by the
press. The first frame with a difference shows the press's direct effect
(the player's sprite); effects of effects (the screen scrolls at another speed,
the opponent reacts, a ball bounces elsewhere) come later and are left out.
Score digits, timers and static lines are the same in both runs, so they can
never respond.

Each start (seed, no-op length) and each action is one probe. Every probe's
first responding pixels are split into blobs, each described by its colours
(those of the press run's pixels, not the background). The player's colour is
the one with most votes (each answered probe gives one vote, shared by the
colours that responded in it); over the probes where anything responded, its
**confidence** is the share where an object of its colours, and only it,
responded, and the **margin** is its share of the votes minus the runner-up's
(the responding colour not of the player with most votes).
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field

import cv2
import numpy as np

from pct_core.binding.envs import make_env
from pct_core.errors import EnvError, UsageError
from pct_core.spec.model import EnvKwargs, EnvSpec
from pct_perception.colour import pack_rgb

Rgb = tuple[int, int, int]

SHARE = 0.1
"""A colour is one of a blob's colours when it makes up at least this share of its pixels."""
SETTLE = 2
"""Frames after the first difference that still count as the direct response."""
DOUBTFUL = 0.5
"""A player that responded in fewer of the answered probes than this is a doubtful guess..."""
DOUBTFUL_MARGIN = 0.25
"""...and so is one whose margin over the runner-up is below this."""


def _unpack(value: int) -> Rgb:
    return (value >> 16) & 255, (value >> 8) & 255, value & 255


@dataclass(frozen=True)
class Blob:
    """One group of pixels that a press changed, in its first frames."""

    colours: tuple[Rgb, ...]
    """Its colours in the press run (not the background), most pixels first."""
    rows: tuple[int, int]
    columns: tuple[int, int]
    shifts: tuple[tuple[float, float], ...]
    """For each colour: its centre near the blob in the press run minus in the baseline at the
    probe's end (x, y px)."""


@dataclass(frozen=True)
class Probe:
    """One start and one action: the blobs that first responded (empty: nothing did)."""

    start: int
    action: str
    lag: int | None
    """Frames from the first press to the first difference (``None``: no difference)."""
    blobs: tuple[Blob, ...]


@dataclass(frozen=True)
class Control:
    """The verdict of all probes: the controlled object's colours, where, and how sure.

    Shares are over the *answered* probes, those where anything responded (a press that
    cannot move the player further, DOWN at the bottom, answers nothing).
    """

    probes: tuple[Probe, ...]
    colours: tuple[Rgb, ...]
    """The player's colours (empty: nothing responded in any probe)."""
    rows: tuple[int, int] | None
    columns: tuple[int, int] | None
    responded: float
    """Share of answered probes where an object of the player's colours responded."""
    confidence: float
    """Share of answered probes where an object of the player's colours, and only it, responded."""
    runner_up: tuple[Rgb, ...]
    """The main colour of the other responder with most votes (empty if none)."""
    margin: float
    """(the player's votes - the runner-up's) / answered probes."""
    axis: str | None
    """The axis along which presses moved it most (``None`` without a player)."""
    moved: tuple[float, float] = (0.0, 0.0)
    """How far presses moved it in all, along x and along y (px, summed over the probes)."""
    counts: dict[Rgb, int] = field(default_factory=dict)
    """For every responding colour, the probes it responded in."""

    @property
    def found(self) -> bool:
        return bool(self.colours)

    @property
    def answered(self) -> int:
        return sum(1 for p in self.probes if p.blobs)

    @property
    def doubtful(self) -> bool:
        return not self.found or self.responded < DOUBTFUL or self.margin < DOUBTFUL_MARGIN

    def verdict(self) -> str:
        """One plain sentence: the guess and how sure it is."""
        if not self.found:
            return ("no object responded to any action in any probe: no player found (the game "
                    "may need a start action, or longer no-ops)")
        other = [list(c) for c in self.runner_up] if self.runner_up else "no other object"
        text = (f"the object of colours {[list(c) for c in self.colours]} responded in "
                f"{self.responded:.0%} of the {self.answered} probes that answered (of "
                f"{len(self.probes)}), alone in {self.confidence:.0%}; margin "
                f"{self.margin:+.0%} of the votes over {other}")
        return ("DOUBTFUL: " + text + "; check it in the pictures") if self.doubtful else text


def _diff_blobs(pressed: np.ndarray, base: np.ndarray, first: int,
                background: int) -> tuple[Blob, ...]:
    """The blobs of pixels differing in frames ``first .. first+SETTLE`` (press vs baseline)."""
    end = min(len(pressed), first + SETTLE + 1)
    differ = (pressed[first:end] != base[first:end]).any(axis=3).any(axis=0)
    mask = cv2.dilate(differ.astype(np.uint8), np.ones((3, 3), np.uint8))
    n, labels = cv2.connectedComponents(mask, connectivity=8)
    last_p, last_b = pack_rgb(pressed[-1]), pack_rgb(base[-1])
    window_p = pack_rgb(pressed[end - 1])
    blobs = []
    for i in range(1, n):
        where = (labels == i) & differ
        values, counts = np.unique(window_p[where], return_counts=True)
        keep = [(int(v), int(c)) for v, c in zip(values, counts) if int(v) != background]
        total = sum(c for _, c in keep)
        colours = [v for v, c in sorted(keep, key=lambda vc: -vc[1]) if c >= SHARE * total]
        if not colours:  # it left a spot of background: the colours it had in the baseline
            bv, bc = np.unique(pack_rgb(base[end - 1])[where], return_counts=True)
            colours = [int(v) for v, c in sorted(zip(bv, bc), key=lambda vc: -vc[1])
                       if int(v) != background][:1]
            if not colours:
                continue
        ys, xs = np.nonzero(where)
        rows, cols = (int(ys.min()), int(ys.max())), (int(xs.min()), int(xs.max()))
        shifts = tuple(_shift(last_p, last_b, v, rows, cols) for v in colours)
        blobs.append(Blob(tuple(_unpack(v) for v in colours), rows, cols, shifts))
    return tuple(blobs)


def _shift(last_p: np.ndarray, last_b: np.ndarray, colour: int, rows: tuple[int, int],
           cols: tuple[int, int], reach: int = 16) -> tuple[float, float]:
    """How far the colour's pixels near the blob moved: press run minus baseline (x, y)."""
    r0, r1 = max(0, rows[0] - reach), rows[1] + reach + 1
    c0, c1 = max(0, cols[0] - reach), cols[1] + reach + 1
    centres = []
    for frame in (last_p, last_b):
        ys, xs = np.nonzero(frame[r0:r1, c0:c1] == colour)
        if len(xs) == 0:
            return 0.0, 0.0
        centres.append((float(xs.mean()), float(ys.mean())))
    (px, py), (bx, by) = centres
    return px - bx, py - by


def run_probes(env_id: str, *, starts: int = 3, noops: int = 60, press: int = 8,
               seed: int = 0) -> tuple[Probe, ...]:
    """Press every action from ``starts`` emulator states and compare with no press.

    Start ``k`` is seed ``seed + k`` after ``noops + 17 k`` NOOP frames.
    """
    if starts < 1 or press < 1:
        raise UsageError(f"--starts and --probe-frames must be >= 1, got {starts} and {press}")
    spec = EnvSpec(id=env_id, kwargs=EnvKwargs(obs_type="rgb", frameskip=1,
                                                repeat_action_probability=0.0))
    try:
        env = make_env(spec)
    except EnvError as exc:
        raise UsageError(str(exc)) from None
    probes: list[Probe] = []
    try:
        ale = env.unwrapped.ale
        meanings = tuple(env.unwrapped.get_action_meanings())
        neutral = meanings.index("NOOP") if "NOOP" in meanings else 0
        for k in range(starts):
            env.reset(seed=seed + k)
            for _ in range(noops + 17 * k):
                env.step(neutral)
            state = ale.cloneState()

            def play(action: int) -> np.ndarray:
                ale.restoreState(state)
                frames = []
                for _ in range(press):
                    ale.act(env.unwrapped._action_set[action])
                    frames.append(ale.getScreenRGB())
                return np.stack(frames)

            base = play(neutral)
            background = _most_common(base[0])
            for index, meaning in enumerate(meanings):
                if index == neutral:
                    continue
                pressed = play(index)
                differ = (pressed != base).any(axis=(1, 2, 3))
                if not differ.any():
                    probes.append(Probe(k, meaning, None, ()))
                    continue
                first = int(np.argmax(differ))
                probes.append(Probe(k, meaning, first, _diff_blobs(pressed, base, first,
                                                                     background)))
    finally:
        env.close()
    return tuple(probes)


def _most_common(frame: np.ndarray) -> int:
    values, counts = np.unique(pack_rgb(frame), return_counts=True)
    return int(values[np.argmax(counts)])


def judge(probes: tuple[Probe, ...]) -> Control:
    """The controlled object from the probes (see the module's docstring)."""
    counts: Counter[Rgb] = Counter()
    weights: Counter[Rgb] = Counter()
    for probe in probes:
        found = {c for blob in probe.blobs for c in blob.colours}
        counts.update(found)
        # a press that changes the whole scene (Skiing's slopes scroll at another speed)
        # says little about which object is the player: its colours share one vote
        weights.update({c: 1.0 / len(found) for c in found})
    if not counts:
        return Control(probes, (), None, None, 0.0, 0.0, (), 0.0, None, {})
    top = max(weights, key=lambda c: (weights[c], counts[c]))
    # its other colours: those found in the same blobs as the top colour in at least half the
    # probes it is in (Kaboom!'s striped buckets, a player's shirt and skin)
    together: Counter[Rgb] = Counter()
    for probe in probes:
        together.update({c for blob in probe.blobs if top in blob.colours for c in blob.colours})
    mine = tuple(c for c, n in together.most_common() if n * 2 >= counts[top])
    alone = mine_n = 0
    moves_only = any("FIRE" not in p.action for p in probes if p.blobs)
    other: Counter[Rgb] = Counter()
    rows: list[int] = []
    cols: list[int] = []
    shift_x = shift_y = 0.0
    for probe in probes:
        kinds = [set(blob.colours) & set(mine) for blob in probe.blobs]
        if probe.blobs and all(kinds):
            alone += 1
        if any(kinds):
            mine_n += 1
        for blob, kind in zip(probe.blobs, kinds):
            if kind:
                rows += list(blob.rows)
                cols += list(blob.columns)
                for colour, (dx, dy) in zip(blob.colours, blob.shifts):
                    # FIRE's shot has the player's colour and flies off: moves decide the axis
                    if colour in mine and (moves_only is False or "FIRE" not in probe.action):
                        shift_x, shift_y = shift_x + abs(dx), shift_y + abs(dy)
        other.update({c for blob, kind in zip(probe.blobs, kinds) if not kind
                      for c in blob.colours[:1]})
    n = sum(1 for p in probes if p.blobs)
    runner = max(other, key=lambda c: (weights[c], other[c])) if other else None
    runner_up = (runner,) if runner else ()
    # the votes: each answered probe's one vote shared by the colours that responded in it
    votes = theirs = 0.0
    for probe in probes:
        found = {c for blob in probe.blobs for c in blob.colours}
        if found:
            votes += len(found & set(mine)) / len(found)
            theirs += (runner in found) / len(found)
    axis = "x" if shift_x >= shift_y else "y"
    return Control(probes, mine, (min(rows), max(rows)), (min(cols), max(cols)), mine_n / n,
                   alone / n, runner_up, (votes - theirs) / n, axis, (shift_x, shift_y),
                   dict(counts))


def axes(control: Control | None, axis: str) -> tuple[str, ...]:
    """``axis``, and the other one too if presses moved the player along both (a tennis
    player, a boxer: at least a third as far along the other)."""
    if control is None or not control.found:
        return (axis,)
    x, y = control.moved
    other = "y" if axis == "x" else "x"
    return (axis, other) if min(x, y) >= max(x, y) / 3 else (axis,)
