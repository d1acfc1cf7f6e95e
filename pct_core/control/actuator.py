"""The bottom of the tree: from the units' outputs to the game's one discrete action.

Actions are looked up by meaning (``RIGHT``, ``LEFT``, ``NOOP``, ``FIRE``) in
the environment's own action list, so the same YAML works with the minimal
and the full 18-action set.

An actuator has one or more **axes**. Each axis turns one unit's output (its
drive) into a pressed direction (+1, -1 or 0) with its own dead band and
button-press integrator. The directions of all axes are then combined into one
action by meaning: the ALE names an action by the buttons it holds, vertical
first, then horizontal, then fire (``UP`` + ``RIGHT`` + ``FIRE`` is
``UPRIGHTFIRE``; nothing pressed is ``NOOP``), so a combination is looked up
as the set of its parts. The one-axis form of the YAML (``positive``,
``negative``, ``neutral``) is one axis whose three directions map directly to
the three named actions, exactly as before several axes existed.
"""

from __future__ import annotations

import itertools
from collections.abc import Hashable, Mapping, Sequence

from pct_core.spec.model import ActuatorSpec, AxisSpec

PARTS = ("UP", "DOWN", "RIGHT", "LEFT", "FIRE")
"""The buttons an ALE action meaning is made of, in the order the ALE writes them."""
NEUTRAL = "NOOP"
OPPOSITE = {"UP": "DOWN", "DOWN": "UP", "RIGHT": "LEFT", "LEFT": "RIGHT"}


def parts_of(meaning: str) -> frozenset[str] | None:
    """The buttons of an ALE action meaning (``"UPLEFTFIRE"`` -> UP, LEFT, FIRE), or ``None``.

    ``NOOP`` is the empty set; a name that is not a concatenation of
    :data:`PARTS` in the ALE's order (vertical, horizontal, fire) gives ``None``.
    """
    if meaning == NEUTRAL:
        return frozenset()
    rest, found = meaning, []
    for group in (("UP", "DOWN"), ("RIGHT", "LEFT"), ("FIRE",)):
        for part in group:
            if rest.startswith(part):
                found.append(part)
                rest = rest[len(part):]
                break
    return frozenset(found) if found and not rest else None


def combined_name(parts: frozenset[str]) -> str:
    """The ALE name of a set of buttons: ``{FIRE, UP, LEFT}`` -> ``UPLEFTFIRE``; none: ``NOOP``."""
    if any(OPPOSITE.get(p) in parts for p in parts):
        return "+".join(p for p in PARTS if p in parts)  # e.g. UP+DOWN: no such action
    return "".join(p for p in PARTS if p in parts) or NEUTRAL


def directions_of(axis: AxisSpec) -> tuple[int, ...]:
    """The directions an axis can press: (-1, 0, 1), or (0, 1) for a one-direction axis."""
    return (-1, 0, 1) if axis.negative is not None else (0, 1)


def combinations(axes: Mapping[str, AxisSpec]) -> list[tuple[tuple[int, ...], str]]:
    """Every tuple of axis directions with the name of the action it combines into.

    Raises ``ValueError`` when an axis's action is not made of :data:`PARTS`.
    """
    parts: list[dict[int, frozenset[str]]] = []
    for name, axis in axes.items():
        by_direction = {0: frozenset()}
        for direction, meaning in ((1, axis.positive), (-1, axis.negative)):
            if meaning is None:
                continue
            found = parts_of(meaning)
            if not found:
                raise ValueError(f"axis {name!r}: {meaning!r} is not a combination of "
                                 + ", ".join(PARTS))
            by_direction[direction] = found
        parts.append(by_direction)
    table = []
    for directions in itertools.product(*(directions_of(a) for a in axes.values())):
        pressed = frozenset().union(*(p[d] for p, d in zip(parts, directions)))
        table.append((directions, combined_name(pressed)))
    return table


ALE_ORDER = ("NOOP", "FIRE", "UP", "RIGHT", "LEFT", "DOWN", "UPRIGHT", "UPLEFT", "DOWNRIGHT",
             "DOWNLEFT", "UPFIRE", "RIGHTFIRE", "LEFTFIRE", "DOWNFIRE", "UPRIGHTFIRE",
             "UPLEFTFIRE", "DOWNRIGHTFIRE", "DOWNLEFTFIRE")
"""The 18 actions of the full Atari action set, in the ALE's order."""


def missing_combinations(axes: Mapping[str, AxisSpec], action_meanings: Sequence[str]) -> list[str]:
    """The combined action names the axes can ask for that the game does not offer (ALE order)."""
    offered = {parts_of(m) for m in action_meanings} - {None}
    missing = {name for _, name in combinations(axes) if parts_of(name) not in offered}
    rank = {name: i for i, name in enumerate(ALE_ORDER)}
    return sorted(missing, key=lambda name: (rank.get(name, len(rank)), name))


def _index_of_parts(action_meanings: Sequence[str]) -> dict[frozenset[str], int]:
    index: dict[frozenset[str], int] = {}
    for i, meaning in enumerate(action_meanings):
        parts = parts_of(meaning)
        if parts is not None:
            index.setdefault(parts, i)
    return index


class Axis:
    """One axis: dead band, direction, the button-press integrator and its press rate.

    Each step (see :meth:`press`): the direction is +1 / -1 / 0 for a drive
    above the band, below minus the band (only if the axis has a negative
    action), or inside it; the band is ``dead_band``, plus the weighted signals
    of ``dead_band_signals`` and the weighted outputs (this step's) of the units of
    ``dead_band_units`` if any (at least 0); the integrator counts consecutive presses in the
    same direction, and when the count reaches ``press_limit`` the step is a
    release (0) and the count resets; ``press_rate`` (the signed presses,
    averaged with time constant ``press_rate_slow``) is updated.
    """

    __slots__ = ("name", "dead_band", "band_signals", "band_keys", "band_units", "moving_band",
                 "press_limit", "rate_slow", "two_way", "count", "direction", "press_rate",
                 "pressed")

    def __init__(self, name: str, spec: AxisSpec, units: Mapping[str, object] | None = None
                 ) -> None:
        self.name = name
        self.dead_band = spec.dead_band
        self.band_signals = tuple(spec.dead_band_signals.items())
        self.band_keys: tuple[tuple[Hashable, float], ...] = self.band_signals
        """``band_signals`` as this step's signals are read: by name, or by position."""
        self.band_units = tuple((units[unit], weight)  # type: ignore[index]
                                for unit, weight in spec.dead_band_units.items())
        """(unit, weight) pairs; each unit is read for its ``output`` (``units`` maps the names)."""
        self.moving_band = bool(self.band_signals or self.band_units)
        self.press_limit = spec.press_limit
        self.rate_slow = spec.press_rate_slow
        self.two_way = spec.negative is not None
        self.reset()

    def reset(self) -> None:
        self.count = 0
        self.direction = 0
        self.press_rate = 0.0
        self.pressed = 0

    def band(self, signals: dict[str, float]) -> float:
        """This step's dead band: ``dead_band`` plus the weighted band signals and units' outputs,
        at least 0."""
        band = self.dead_band
        for key, weight in self.band_keys:
            band += weight * signals[key]
        for unit, weight in self.band_units:
            band += weight * unit.output  # type: ignore[attr-defined]
        return band if band > 0.0 else 0.0

    def press(self, drive: float, signals: dict[str, float] | None = None) -> int:
        """This step's pressed direction for ``drive`` (``signals`` for the band's signals)."""
        band = self.band(signals) if self.moving_band else self.dead_band  # type: ignore[arg-type]
        if drive > band:
            direction = 1
        elif drive < -band and self.two_way:
            direction = -1
        else:
            direction = 0
        if direction == 0 or direction != self.direction:
            self.count = 0
        self.direction = direction
        if direction:
            self.count += 1
            if self.press_limit and self.count >= self.press_limit:
                self.count = 0
                direction = 0
        self.pressed = direction
        self.press_rate += (direction - self.press_rate) / self.rate_slow
        return direction

    def hold(self) -> None:
        """A step on which a launch overrides this axis: nothing pressed, the rate decays."""
        self.count = 0
        self.pressed = 0
        self.press_rate -= self.press_rate / self.rate_slow


class Actuator:
    """The axes, their combination into one action, and ball launch.

    Each step (see :meth:`act`):

    1. if launching is enabled and the launch signal is > 0.5, press the launch
       action on one step in ``every`` (``between``, by default neutral, on the others);
       every axis is held
       (its count resets and its press rate decays towards 0);
    2. else every axis presses its direction for its drive (:class:`Axis`);
    3. the directions are combined into the action whose meaning is their
       combination, from a table built once.

    ``press_rate`` and ``pressed`` are the first axis's (the only one's in the
    one-axis form); every axis's are on :attr:`axes`.
    """

    __slots__ = ("axes", "launch_signal", "launch_every", "_first", "_table", "_strides",
                 "_neutral", "_launch", "_between", "_launch_key", "launch_count", "action")

    def __init__(self, spec: ActuatorSpec, action_meanings: Sequence[str],
                 launch_action: str | None, launch_signal: str | None,
                 default_input: str = "", units: Mapping[str, object] | None = None) -> None:
        axis_specs = spec.axis_specs(default_input)
        self.axes = tuple(Axis(name, axis, units) for name, axis in axis_specs.items())
        self._first = self.axes[0]
        index = {meaning: i for i, meaning in enumerate(action_meanings)}
        self._neutral = index[spec.neutral if spec.axes is None else NEUTRAL]
        self._table, self._strides = self._build_table(spec, axis_specs, action_meanings, index)
        enabled = spec.launch.enabled and launch_action is not None and launch_signal is not None
        self._launch = index[launch_action] if enabled else None
        between = spec.launch.between
        self._between = index[between] if between is not None else self._neutral
        self.launch_signal = launch_signal if enabled else None
        self._launch_key: Hashable | None = self.launch_signal
        """``launch_signal`` as this step's signals are read: by name, or by position."""
        self.launch_every = spec.launch.every
        self.reset()

    def read_signals_by(self, keys: Mapping[str, int]) -> None:
        """Read the launch and dead-band signals by position (``keys``: name -> position) from
        now on: the signals given to :meth:`act` are then a list in that layout."""
        if self.launch_signal is not None:
            self._launch_key = keys[self.launch_signal]
        for axis in self.axes:
            axis.band_keys = tuple((keys[name], weight) for name, weight in axis.band_signals)

    @staticmethod
    def _build_table(spec: ActuatorSpec, axes: Mapping[str, AxisSpec],
                     action_meanings: Sequence[str],
                     index: Mapping[str, int]) -> tuple[list[int], tuple[int, ...]]:
        """Action index for every tuple of directions, at ``sum((d + 1) * stride)``."""
        strides = tuple(3 ** k for k in range(len(axes)))
        table = [index[NEUTRAL] if NEUTRAL in index else 0] * 3 ** len(axes)
        if spec.axes is None:  # one axis: the three named actions, as written
            for direction, meaning in ((-1, spec.negative), (0, spec.neutral), (1, spec.positive)):
                table[direction + 1] = index[meaning]  # type: ignore[index]
            return table, strides
        by_parts = _index_of_parts(action_meanings)
        for directions, name in combinations(axes):
            key = sum((d + 1) * s for d, s in zip(directions, strides))
            parts = parts_of(name)
            if parts not in by_parts:
                raise ValueError(f"the game has no action {name} (actions: "
                                 f"{', '.join(action_meanings)})")
            table[key] = by_parts[parts]
        return table, strides

    @property
    def press_rate(self) -> float:
        """The first axis's press rate (the ``press_rate`` signal)."""
        return self._first.press_rate

    @property
    def pressed(self) -> int:
        """The first axis's pressed direction this step (+1, -1, 0)."""
        return self._first.pressed

    def reset(self) -> None:
        for axis in self.axes:
            axis.reset()
        self.launch_count = 0
        self.action = self._neutral

    def _launching(self, signals: dict[str, float]) -> bool:
        """Step 1: while a launch is needed, press it (or neutral) and hold every axis."""
        if self._launch_key is not None and signals[self._launch_key] > 0.5:
            self.launch_count += 1
            for axis in self.axes:
                axis.hold()
            pressing = (self.launch_count - 1) % self.launch_every == 0
            self.action = self._launch if pressing else self._between  # type: ignore[assignment]
            return True
        self.launch_count = 0
        return False

    def act(self, drives: Sequence[float], signals: dict[str, float]) -> int:
        """Return the action index for this step's drives (one per axis, in axis order)."""
        if self._launching(signals):
            return self.action
        key = 0
        for axis, drive, stride in zip(self.axes, drives, self._strides):
            key += (axis.press(drive, signals) + 1) * stride
        self.action = self._table[key]
        return self.action

    def act_one(self, drive: float, signals: dict[str, float]) -> int:
        """:meth:`act` for the first axis only: the one-axis actuator's per-step call.

        The test for a launch is written out here (it is :meth:`_launching`'s
        first line), so a step that does not launch makes one call fewer.
        """
        launch_signal = self._launch_key
        if launch_signal is not None and signals[launch_signal] > 0.5 \
                and self._launching(signals):
            return self.action
        self.launch_count = 0
        self.action = action = self._table[self._first.press(drive, signals) + 1]
        return action
