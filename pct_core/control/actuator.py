"""The bottom of the tree: from the last unit's output to the game's discrete action.

Actions are looked up by meaning (``RIGHT``, ``LEFT``, ``NOOP``, ``FIRE``) in
the environment's own action list, so the same YAML works with the minimal
and the full 18-action set.
"""

from __future__ import annotations

from collections.abc import Sequence

from pct_core.spec.model import ActuatorSpec


class Actuator:
    """Dead band, direction, the button-press integrator, and ball launch.

    Each step (see :meth:`act`):

    1. if launching is enabled and the launch signal is > 0.5, press the launch
       action on one step in ``every`` (neutral otherwise);
    2. else the direction is +1 / -1 / 0 for a drive above ``dead_band``,
       below ``-dead_band``, or inside it;
    3. the button-press integrator counts consecutive presses in the same
       direction; when the count reaches ``press_limit`` the step is a release
       (neutral) and the count resets;
    4. ``press_rate`` (the signed presses, averaged with time constant
       ``press_rate_slow``) is updated; the hierarchy offers it as a signal.
    """

    __slots__ = ("dead_band", "press_limit", "rate_slow", "launch_signal", "launch_every",
                 "_positive", "_negative", "_neutral", "_launch", "count", "direction",
                 "press_rate", "launch_count", "action", "pressed")

    def __init__(self, spec: ActuatorSpec, action_meanings: Sequence[str],
                 launch_action: str | None, launch_signal: str | None) -> None:
        index = {meaning: i for i, meaning in enumerate(action_meanings)}
        self._positive = index[spec.positive]
        self._negative = index[spec.negative]
        self._neutral = index[spec.neutral]
        enabled = spec.launch.enabled and launch_action is not None and launch_signal is not None
        self._launch = index[launch_action] if enabled else None
        self.launch_signal = launch_signal if enabled else None
        self.launch_every = spec.launch.every
        self.dead_band = spec.dead_band
        self.press_limit = spec.press_limit
        self.rate_slow = spec.press_rate_slow
        self.reset()

    def reset(self) -> None:
        self.count = 0
        self.direction = 0
        self.press_rate = 0.0
        self.launch_count = 0
        self.action = self._neutral
        self.pressed = 0

    def act(self, drive: float, signals: dict[str, float]) -> int:
        """Return the action index for this step's drive."""
        if self.launch_signal is not None and signals[self.launch_signal] > 0.5:
            self.launch_count += 1
            self.count = 0
            self.pressed = 0
            self.press_rate -= self.press_rate / self.rate_slow
            pressing = (self.launch_count - 1) % self.launch_every == 0
            self.action = self._launch if pressing else self._neutral
            return self.action
        self.launch_count = 0
        if drive > self.dead_band:
            direction = 1
        elif drive < -self.dead_band:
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
        self.action = (self._positive if direction > 0 else
                       self._negative if direction < 0 else self._neutral)
        return self.action
