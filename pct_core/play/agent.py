"""An agent: a perceiver and a hierarchy, built from a checked spec."""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from operator import itemgetter

import numpy as np

from pct_core.api import Perceiver
from pct_core.binding.check import CheckedSpec
from pct_core.control.hierarchy import Hierarchy
from pct_core.control.lookahead import Lookahead, follow_ups
from pct_core.errors import PerceptionError, exception_line


class Agent:
    """Perceive a frame, control, return an action: the whole closed loop on the agent side.

    Every step the perceiver's declared signals are checked at the cost of one
    sum: a missing signal, a value that is not a number, NaN or an infinity
    stops the episode with a :class:`~pct_core.errors.PerceptionError` naming the
    perception and the signal, instead of a controller that silently never moves.

    A perceiver that hands its values back by position (the optional
    ``signal_order`` and ``perceive_values`` of
    :class:`~pct_core.api.PositionalPerceiver`) is stepped through them: the
    hierarchy reads the values where they are and no dict is built per step;
    :attr:`signals` builds the dict only when it is asked for (tracing,
    recording), with the same names, values and order.

    A spec's look-aheads (``lookahead:``) run after the perceiver, every step: each asks the
    perceiver for the state its forward model reads (``model_state``), scores its candidates
    (:class:`~pct_core.control.lookahead.Lookahead`) and adds its signals after the
    perceiver's, before the hierarchy steps.
    """

    def __init__(self, checked: CheckedSpec) -> None:
        self.checked = checked
        provider = checked.provider
        try:
            self.perceiver: Perceiver = provider.factory(checked.params, checked.env_info)
        except (Exception, SystemExit) as exc:  # the plugin's code: one line, exit code 1
            raise PerceptionError(f"perception '{provider.name}' could not be built: "
                                  f"{exception_line(exc)}") from None
        self._declared = names = tuple(provider.signals_of(checked.params))
        self._values = (itemgetter(*names) if len(names) >= 2
                        else lambda s: tuple(s[n] for n in names))
        self._order = self._signal_order(provider.name, names)
        """The perceiver's ``signal_order`` if it hands its values back by position, else None."""
        self._count = len(names)
        self._lookaheads = self._build_lookaheads()
        """The spec's look-aheads, each with the perceiver's state getter."""
        self._look_names = extra = tuple(n for look, _ in self._lookaheads
                                         for n in look.signal_names)
        self.hierarchy = Hierarchy(checked, None if self._order is None
                                   else (*self._order, *extra))
        self._signals: dict[str, float] | None = {}
        note = getattr(self.perceiver, "note_action", None)
        self._note = note if callable(note) else None
        """The perceiver's ``note_action`` (its own presses, optional), or None."""
        if self._order is not None:
            self.act = self._act_by_position  # type: ignore[method-assign]

    def _build_lookaheads(self) -> tuple[tuple[Lookahead, Callable[[str], object]], ...]:
        """Each look-ahead of the spec, with the perceiver's ``model_state``."""
        checked = self.checked
        if not checked.lookahead:
            return ()
        state = getattr(self.perceiver, "model_state", None)
        if not callable(state):
            raise PerceptionError(f"perception '{checked.provider.name}' declares states but "
                                  "its perceiver has no model_state(kind) method")
        return tuple((look, state) for look in lookaheads_of(checked))

    def _look(self) -> list[float]:
        """This step's look-ahead signals, every look-ahead's in order, checked as the
        perceiver's are (one sum; a score that is not a finite number stops the episode)."""
        looks = self._lookaheads
        if len(looks) == 1:
            look, state = looks[0]
            values = look.values(state(look.state))
        else:
            values = []
            for look, state in looks:
                values += look.values(state(look.state))
        try:
            total = sum(values)
            if total - total != 0.0:
                self._check_look(values)
        except TypeError:
            self._check_look(values)
        return values

    def _check_look(self, values: list[object]) -> None:
        """Raise naming the look-ahead signal whose value is not a finite number."""
        for name, value in zip(self._look_names, values):
            if isinstance(value, str) or not isinstance(value, (int, float, np.number)) \
                    or not math.isfinite(value):
                look = name.split(".", 1)[0]
                model = next(item.entry.name for item in self.checked.lookahead
                             if item.name == look)
                raise PerceptionError(f"look-ahead '{look}' (forward model '{model}') gave "
                                      f"{value!r:.40} for signal '{name}' (scores must be "
                                      "finite numbers)")

    def _signal_order(self, name: str, declared: tuple[str, ...]) -> tuple[str, ...] | None:
        """The perceiver's ``signal_order`` (checked: the declared signals, each once), or None
        for a perceiver without ``perceive_values``."""
        perceiver = self.perceiver
        if not callable(getattr(perceiver, "perceive_values", None)):
            return None
        try:
            order = tuple(getattr(perceiver, "signal_order"))
        except (Exception, SystemExit) as exc:
            raise PerceptionError(f"perception '{name}' has perceive_values but no usable "
                                  f"signal_order: {exception_line(exc)}") from None
        if len(set(order)) != len(order) or set(order) != set(declared) \
                or not all(isinstance(signal, str) for signal in order):
            raise PerceptionError(f"perception '{name}' gives signal_order {list(order)!r:.200}, "
                                  f"not its declared signals each once ({', '.join(declared)})")
        return order

    @property
    def signals(self) -> dict[str, float]:
        """This step's signals by name: the perceiver's and the core's (``press_rate``, ...).

        From a perceiver that hands its values back by position the dict is
        built here, once per step and only if asked for.
        """
        signals = self._signals
        if signals is None:
            layout = self.hierarchy.signal_layout
            signals = self._signals = dict(zip(layout, self.hierarchy.signal_values))  # type: ignore[arg-type]
        return signals

    @signals.setter
    def signals(self, signals: dict[str, float]) -> None:
        self._signals = signals

    def reset(self, frame: np.ndarray, seed: int | None = None) -> None:
        """Start a new episode whose first observation is ``frame``; ``seed`` is the episode's.

        The seed reaches the output functions that draw random numbers (``ecoli``).
        """
        self.perceiver.reset(frame)
        self.hierarchy.reset(seed)
        self._signals = {}

    def act(self, frame: np.ndarray) -> int:
        """One step of the loop: signals from the frame, then the hierarchy's action."""
        self._signals = signals = self.perceiver.perceive(frame)
        try:
            total = sum(self._values(signals))
            if total - total != 0.0:  # NaN or an infinity somewhere (or a finite overflow)
                self._check_each(signals)
        except (KeyError, TypeError, AttributeError):
            self._check_each(signals)
        if self._lookaheads:
            signals.update(zip(self._look_names, self._look()))
        action = self.hierarchy.step(signals)
        if self._note is not None:
            self._note(action)
        return action

    def _act_by_position(self, frame: np.ndarray) -> int:
        """:meth:`act` for a perceiver that hands its values back by position: the same check
        (one sum, and a count), then the hierarchy steps on the values as they are."""
        values = self.perceiver.perceive_values(frame)  # type: ignore[attr-defined]
        self._signals = None
        try:
            total = sum(values)
            if total - total != 0.0 or len(values) != self._count:  # type: ignore[arg-type]
                self._check_values(values)
        except TypeError:
            self._check_values(values)
        if self._lookaheads:
            values = [*values, *self._look()]
        action = self.hierarchy.step_values(values)
        if self._note is not None:
            self._note(action)
        return action

    def _check_values(self, values: object) -> None:
        """:meth:`_check_each` for values by position: raise naming the wrong signal, or return
        if there is one finite number for each signal of ``signal_order``."""
        name, order = self.checked.provider.name, self._order
        assert order is not None
        if isinstance(values, (str, bytes, dict)) or not isinstance(values, (Sequence, np.ndarray)):
            raise PerceptionError(f"perception '{name}' returned {type(values).__name__} from "
                                  "perceive_values, not a sequence of signal values")
        if len(values) < len(order):
            raise PerceptionError(f"perception '{name}' did not return its declared "
                                  f"signal '{order[len(values)]}'")
        if len(values) > len(order):
            raise PerceptionError(f"perception '{name}' returned {len(values)} values for its "
                                  f"{len(order)} signals")
        for signal, value in zip(order, values):
            self._check_value(name, signal, value)

    def _check_each(self, signals: object) -> None:
        """Find the signal that is wrong and raise; return if every one is a finite number."""
        name = self.checked.provider.name
        if not isinstance(signals, dict):
            raise PerceptionError(f"perception '{name}' returned {type(signals).__name__}, "
                                  "not a dict of signal values")
        for signal in self._declared:
            if signal not in signals:
                raise PerceptionError(f"perception '{name}' did not return its declared "
                                      f"signal '{signal}'")
            self._check_value(name, signal, signals[signal])

    @staticmethod
    def _check_value(name: str, signal: str, value: object) -> None:
        """Raise if ``value`` (signal ``signal`` of perception ``name``) is not a finite number."""
        if isinstance(value, str) or not isinstance(value, (int, float, np.number)):
            raise PerceptionError(f"perception '{name}' returned {type(value).__name__} "
                                  f"{value!r:.40} for signal '{signal}', not a number")
        if not math.isfinite(value):
            raise PerceptionError(f"perception '{name}' returned {value} for signal "
                                  f"'{signal}' (signals must be finite numbers)")


def lookaheads_of(checked: CheckedSpec) -> tuple[Lookahead, ...]:
    """The spec's look-aheads, each with its forward model built for the spec's environment
    (a model that cannot be built: :class:`~pct_core.errors.PerceptionError`, one line)."""
    out = []
    for item in checked.lookahead:
        try:
            model = item.entry.factory(item.params, checked.env_info)
        except (Exception, SystemExit) as exc:  # the plugin's code: one line, exit code 1
            raise PerceptionError(f"forward model '{item.entry.name}' of look-ahead "
                                  f"'{item.name}' could not be built: "
                                  f"{exception_line(exc)}") from None
        section = item.spec
        follow = () if section.follow is None else follow_ups(section.follow, section.horizon)
        out.append(Lookahead(item.name, model, tuple(section.candidates.items()),
                             section.horizon, item.entry.state, follow))
    return tuple(out)
