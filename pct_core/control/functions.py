"""The registry of output functions and input transforms.

An output function maps a unit's amplified error ``gain * error`` (its *drive*)
to the unit's output. Each one is an :class:`OutputFunctionEntry` of a
:class:`FunctionRegistry`: a name, a one-line summary, a pydantic model of its
parameters and a factory. The parameter model is what validates the YAML
(``output: {function: NAME, ...params}``), what ``pct schema`` and
``docs/spec.md`` show, and what labels the unit in ``pct draw``; the factory
builds the stateful function for one unit.

A function that needs more than its drive (a trigger signal, other inputs)
gets it from the :class:`FunctionContext` its factory receives: the context
hands out *getters* (zero-argument closures) that read this step's signals or
another unit's output, and a random generator seeded from the episode's seed.
The factory asks for its getters once, when the hierarchy is built, so a step
costs a call of the function and nothing else.

Plugins add functions with the ``pct_register_functions`` hook
(:mod:`pct_core.api`); the built-ins are :func:`builtin_functions`.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from typing import Annotated, Any, Literal, Protocol

import numpy as np
from pydantic import (
    AfterValidator,
    BaseModel,
    ConfigDict,
    Field,
    Strict,
    field_validator,
    model_validator,
)

from pct_core.control.units import (
    Integrator,
    LeakyIntegrator,
    Limit,
    OutputFunction,
    Proportional,
    Sign,
)
from pct_core.spec.model import ReferenceInput

Getter = Callable[[], float]
KeyPath = tuple[str | int, ...]


class FunctionContext(Protocol):
    """What a factory may ask of the hierarchy it is built into (once, at build time)."""

    unit: str
    """The name of the unit whose output function is being built."""

    def signal(self, name: str) -> Getter:
        """A getter of this step's value of signal ``name``."""
        ...

    def source(self, reference: ReferenceInput) -> Getter:
        """A getter of a reference-like source (constant, units' outputs, signals) this step."""
        ...

    def rng(self) -> np.random.Generator:
        """A generator seeded from the episode's seed and the unit's name (call it in ``reset``)."""
        ...


def _low_below_high(limit: tuple[float, float]) -> tuple[float, float]:
    if not limit[0] < limit[1]:
        raise ValueError(f"limit must be [low, high] with low < high, got {list(limit)}")
    return limit


LimitPair = Annotated[tuple[float, float], Strict(False), AfterValidator(_low_below_high)]
"""``[low, high]``: a YAML list is the pair (``Strict(False)``); its numbers stay strict."""


Source = str | ReferenceInput
"""A signal name, or a reference-like source (``{unit: NAME}``, ``{signal: NAME}``, a sum)."""


class FunctionParams(BaseModel):
    """Base of every parameter model: unknown keys are errors, values cannot change.

    Override :meth:`signals` and :meth:`references` when the function reads
    signals or other units, so that the spec check finds unknown names and the
    wiring (levels, step order, cycles) includes them.
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    def signals(self) -> Iterator[tuple[KeyPath, str]]:
        """Signal names this function reads, with their key path under ``output``."""
        return iter(())

    def references(self) -> Iterator[tuple[KeyPath, ReferenceInput]]:
        """Reference-like sources this function reads, with their key path under ``output``."""
        return iter(())

    def _named(self, key: str) -> Iterator[tuple[KeyPath, str]]:
        """``key``'s value if it is a :data:`Source` written as a signal name."""
        value = getattr(self, key)
        if isinstance(value, str):
            yield (key,), value

    def _sourced(self, key: str) -> Iterator[tuple[KeyPath, ReferenceInput]]:
        """``key``'s value if it is a :data:`Source` written like a reference."""
        value = getattr(self, key)
        if isinstance(value, ReferenceInput):
            yield (key,), value


def read_source(context: FunctionContext, source: Source) -> Getter:
    """A getter of a :data:`Source`: a signal by name, or a reference-like source."""
    return context.signal(source) if isinstance(source, str) else context.source(source)


class _BuiltinParams(FunctionParams):
    """The built-in functions' parameters are strict like the rest of the format: no coercion."""

    model_config = ConfigDict(extra="forbid", frozen=True, strict=True, allow_inf_nan=False)


@dataclass(frozen=True)
class OutputFunctionEntry:
    """One output function: its name, summary, parameter model and factory."""

    name: str
    summary: str
    params: type[FunctionParams]
    factory: Callable[[Any, FunctionContext], OutputFunction]

    def label(self, params: FunctionParams) -> str:
        """``proportional [-6, 6]``, ``leaky_integrator slow 4``: the name and non-default values."""
        text = self.name
        limit = None
        for key, info in type(params).model_fields.items():
            value = getattr(params, key)
            if value == info.default or value is None:
                continue
            if key == "limit":
                limit = value
            elif isinstance(value, (int, float)) and not isinstance(value, bool):
                text += f" {key.replace('_', ' ')} {value:g}"
            elif isinstance(value, str):
                text += f" {key.replace('_', ' ')} {value}"
            elif isinstance(value, (list, tuple)):
                text += f" {key.replace('_', ' ')} {len(value)}"
        if limit is not None:
            text += f" [{limit[0]:g}, {limit[1]:g}]"
        return text


@dataclass
class FunctionRegistry:
    """Output functions by name, in registration order (built-ins first)."""

    entries: dict[str, OutputFunctionEntry] = field(default_factory=dict)

    def register(self, entry: OutputFunctionEntry) -> None:
        """Add ``entry``; a name can be registered once."""
        if not isinstance(entry, OutputFunctionEntry):
            raise TypeError(f"register() takes an OutputFunctionEntry, got {type(entry).__name__}")
        if entry.name in self.entries:
            raise ValueError(f"output function {entry.name!r} is already registered")
        if not (isinstance(entry.params, type) and issubclass(entry.params, FunctionParams)):
            raise TypeError(f"output function {entry.name!r}: params must be a FunctionParams "
                            "subclass")
        self.entries[entry.name] = entry

    def __contains__(self, name: object) -> bool:
        return name in self.entries

    def __getitem__(self, name: str) -> OutputFunctionEntry:
        return self.entries[name]

    @property
    def names(self) -> list[str]:
        return list(self.entries)


# --- the classic output functions -------------------------------------------

def _bounds(limit: tuple[float, float] | None) -> tuple[float, float]:
    return limit if limit is not None else (-math.inf, math.inf)


class ProportionalParams(_BuiltinParams):
    limit: LimitPair | None = Field(None, description="[low, high] clip of the output.")


class LimitParams(_BuiltinParams):
    limit: LimitPair = Field(description="[low, high] clip of the output.")


class IntegratorParams(_BuiltinParams):
    limit: LimitPair | None = Field(None, description="[low, high] clip of the stored value "
                                    "(also its anti-windup).")


class LeakyIntegratorParams(_BuiltinParams):
    slow: float = Field(ge=1.0, description="Time constant in steps (the slowing factor).")
    limit: LimitPair | None = Field(None, description="[low, high] clip of the output.")


class SignParams(_BuiltinParams):
    dead_band: Annotated[float, Field(ge=0.0)] | Source = Field(
        0.0, description="|gain*error| at or below this gives 0: a number, or a signal name "
        "(or a source written like a reference) for a dead band that changes with the game.")

    @field_validator("dead_band", mode="before")
    @classmethod
    def _number_at_least_zero(cls, value: Any) -> Any:
        if isinstance(value, (int, float)) and not isinstance(value, bool) and not value >= 0:
            raise ValueError(f"dead_band must be >= 0, got {value!r}")
        return value

    band_edge: Literal["inside", "outside"] = Field(
        "inside", description="Where |gain*error| equal to the dead band falls: `inside` (0) or "
        "`outside` (-1 or +1); a drive of 0 always gives 0.")

    def signals(self) -> Iterator[tuple[KeyPath, str]]:
        return self._named("dead_band")

    def references(self) -> Iterator[tuple[KeyPath, ReferenceInput]]:
        return self._sourced("dead_band")


class VariableSign:
    """:class:`~pct_core.control.units.Sign` whose dead band is read each step (a signal).

    With ``edge_outside`` a drive exactly at the band's edge gives -1 or +1 (the
    band is the open interval), except a drive of 0.
    """

    __slots__ = ("dead_band", "edge_outside")

    def __init__(self, dead_band: Getter, edge_outside: bool = False) -> None:
        self.dead_band, self.edge_outside = dead_band, edge_outside

    def __call__(self, drive: float) -> float:
        band = self.dead_band()
        if self.edge_outside:
            if drive == 0.0 or -band < drive < band:
                return 0.0
            return 1.0 if drive > 0.0 else -1.0
        if drive > band:
            return 1.0
        if drive < -band:
            return -1.0
        return 0.0

    def reset(self) -> None:
        pass


def _sign(params: SignParams, context: FunctionContext) -> OutputFunction:
    outside = params.band_edge == "outside"
    if isinstance(params.dead_band, (int, float)):
        if not outside:
            return Sign(params.dead_band)
        band = float(params.dead_band)
        return VariableSign(lambda: band, True)
    return VariableSign(read_source(context, params.dead_band), outside)


# --- sample-and-hold, selector, E. coli ---------------------------------------

class Latch:
    """Sample-and-hold: keep a value; take the drive as the new value when a trigger rises.

    The trigger *rises* on a step where it is above ``threshold`` and was not on
    the step before (at the first step of an episode it counts as not above).
    With ``track`` a new sample is taken on every step the trigger is high
    (track-and-hold), not only when it rises. With ``sample`` the value taken is that getter's (another unit's output, a
    signal) instead of the drive; with ``release`` the value goes back to
    ``initial`` whenever the trigger is low, so it is held only while the
    trigger stays high (a choice made once per event, forgotten after it).
    """

    __slots__ = ("trigger", "threshold", "initial", "low", "high", "sample", "release", "track",
                 "value", "was_high")

    def __init__(self, trigger: Getter, threshold: float, initial: float,
                 low: float = -math.inf, high: float = math.inf, sample: Getter | None = None,
                 release: bool = False, track: bool = False) -> None:
        self.trigger, self.threshold, self.initial = trigger, threshold, initial
        self.low, self.high, self.sample, self.release = low, high, sample, release
        self.track = track
        self.reset()

    def __call__(self, drive: float) -> float:
        high = self.trigger() > self.threshold
        if high and (self.track or not self.was_high):
            value = drive if self.sample is None else self.sample()
            self.value = min(max(value, self.low), self.high)
        elif not high and self.release:
            self.value = self.initial
        self.was_high = high
        return self.value

    def reset(self) -> None:
        self.value = self.initial
        self.was_high = False


class LatchParams(_BuiltinParams):
    trigger: Source = Field(description="Signal name (or a source written like a reference, "
                            "e.g. `{unit: NAME}`) whose rise above `threshold` takes a new "
                            "sample of gain*error.")
    threshold: float = Field(0.5, description="The trigger is high above this.")
    initial: float = Field(0.0, description="The held value until the first rise.")
    limit: LimitPair | None = Field(None, description="[low, high] clip of a sample.")
    sample: Source | None = Field(None, description="What is sampled: a signal name or a source "
                                  "written like a reference (e.g. `{unit: NAME}`); null: this "
                                  "unit's gain*error.")
    release: bool = Field(False, description="Go back to `initial` whenever the trigger is low "
                          "(hold only while it stays high).")
    track: bool = Field(False, description="Take a new sample on every step the trigger is high "
                        "(track-and-hold), not only when it rises.")

    def signals(self) -> Iterator[tuple[KeyPath, str]]:
        yield from self._named("trigger")
        yield from self._named("sample")

    def references(self) -> Iterator[tuple[KeyPath, ReferenceInput]]:
        yield from self._sourced("trigger")
        yield from self._sourced("sample")


def _latch(params: LatchParams, context: FunctionContext) -> Latch:
    sample = None if params.sample is None else read_source(context, params.sample)
    return Latch(read_source(context, params.trigger), params.threshold, params.initial,
                 *_bounds(params.limit), sample=sample, release=params.release,
                 track=params.track)


class Cycle:
    """Step through ``values``: ``values[floor(drive / period) mod len(values)]``.

    Fed a count (frames since an event, returns in a rally) it gives a fixed
    schedule that a higher unit can gate: ``values: [1, -1]`` alternates every
    ``period``; ``values: [0, 3, -3], period: 1`` varies something from one
    event to the next.
    """

    __slots__ = ("period", "values", "count")

    def __init__(self, period: float, values: list[float]) -> None:
        self.period, self.values, self.count = period, list(values), len(values)

    def __call__(self, drive: float) -> float:
        return self.values[int(drive // self.period) % self.count]

    def reset(self) -> None:
        pass


class CycleParams(FunctionParams):
    values: list[float] = Field(min_length=1, description="The values, in order.")
    period: float = Field(1.0, gt=0, description="gain*error per value: the output moves to "
                          "the next value each time gain*error grows by this much.")


class Choose:
    """Choose among options by their scores, with hysteresis: the output is an option's index.

    Each step, while ``enable`` is high (or always, without it): the option
    whose score is highest (the lowest index on a tie) is the candidate; a
    candidate other than ``default`` needs a score of at least ``minimum``, else
    ``default`` is chosen. The current choice, unless it is ``default``, is kept
    instead while ``keep_while`` is high or while its own score is at least
    ``keep_above``: a plan is not dropped while it still works (or close to the
    moment it is carried out). While ``enable`` is low the choice is ``default``.
    High means above 0.5.
    """

    __slots__ = ("scores", "minimum", "default", "enable", "keep_while", "keep_above", "current")

    def __init__(self, scores: list[Getter], minimum: float = -math.inf, default: int = 0,
                 enable: Getter | None = None, keep_while: Getter | None = None,
                 keep_above: float = math.inf) -> None:
        self.scores, self.minimum, self.default = scores, minimum, default
        self.enable, self.keep_while, self.keep_above = enable, keep_while, keep_above
        self.reset()

    def __call__(self, drive: float) -> float:
        default = self.default
        if self.enable is not None and not self.enable() > 0.5:
            self.current = default
            return float(default)
        values = [score() for score in self.scores]
        current = self.current
        if current != default and (
                (self.keep_while is not None and self.keep_while() > 0.5)
                or values[current] >= self.keep_above):
            return float(current)
        best, top = 0, values[0]  # the highest score, the lowest index on a tie
        for index in range(1, len(values)):
            if values[index] > top:
                best, top = index, values[index]
        self.current = best if best == default or values[best] >= self.minimum else default
        return float(self.current)

    def reset(self) -> None:
        self.current = self.default


class ChooseParams(FunctionParams):
    scores: list[ReferenceInput] = Field(min_length=1, description="One score per option, each "
                                         "written like a reference (`{signal: NAME}`, "
                                         "`{unit: NAME}`, a sum); the output is the chosen "
                                         "option's index, from 0.")
    minimum: float | None = Field(None, description="Least score for an option other than "
                                  "`default` to be chosen (null: any).")
    default: int = Field(0, ge=0, description="The option chosen when no other qualifies, and "
                         "while `enable` is low.")
    enable: Source | None = Field(None, description="Signal name or source: while it is not "
                                  "above 0.5 the choice is `default` (null: always enabled).")
    keep_while: Source | None = Field(None, description="Signal name or source: while it is "
                                      "above 0.5 the current choice (unless `default`) is kept.")
    keep_above: float | None = Field(None, description="The current choice (unless `default`) "
                                     "is kept while its score is at least this (null: never "
                                     "for its score).")

    @model_validator(mode="after")
    def _default_is_an_option(self) -> ChooseParams:
        if self.default >= len(self.scores):
            raise ValueError(f"default {self.default} is not an option: give it a score "
                             f"({len(self.scores)} given)")
        return self

    def signals(self) -> Iterator[tuple[KeyPath, str]]:
        yield from self._named("enable")
        yield from self._named("keep_while")

    def references(self) -> Iterator[tuple[KeyPath, ReferenceInput]]:
        for index, item in enumerate(self.scores):
            yield ("scores", index), item
        yield from self._sourced("enable")
        yield from self._sourced("keep_while")


def _choose(params: ChooseParams, context: FunctionContext) -> Choose:
    def optional(source: Source | None) -> Getter | None:
        return None if source is None else read_source(context, source)
    return Choose([context.source(item) for item in params.scores],
                  -math.inf if params.minimum is None else params.minimum, params.default,
                  optional(params.enable), optional(params.keep_while),
                  math.inf if params.keep_above is None else params.keep_above)


class Selector:
    """Pass one of several inputs: input ``round(by)``, clipped to the first and last."""

    __slots__ = ("by", "inputs", "last")

    def __init__(self, by: Getter, inputs: list[Getter | None]) -> None:
        self.by, self.inputs, self.last = by, inputs, len(inputs) - 1

    def __call__(self, drive: float) -> float:
        index = int(round(self.by()))
        if index < 0:
            index = 0
        elif index > self.last:
            index = self.last
        chosen = self.inputs[index]
        return drive if chosen is None else chosen()

    def reset(self) -> None:
        pass


class SelectorParams(_BuiltinParams):
    by: Source = Field(description="Signal name (or a source written like a reference, e.g. "
                       "`{unit: NAME}`) that chooses: input number round(by), counted from 0; "
                       "below 0 the first, beyond the end the last.")
    inputs: list[Literal["drive"] | ReferenceInput] = Field(
        min_length=1, description="The inputs, each written like a reference (a number, "
        "`{unit: NAME}`, `{signal: NAME}` or a sum), or `drive` for this unit's gain*error.")

    def signals(self) -> Iterator[tuple[KeyPath, str]]:
        return self._named("by")

    def references(self) -> Iterator[tuple[KeyPath, ReferenceInput]]:
        yield from self._sourced("by")
        for index, item in enumerate(self.inputs):
            if isinstance(item, ReferenceInput):
                yield ("inputs", index), item


def _selector(params: SelectorParams, context: FunctionContext) -> Selector:
    inputs = [None if item == "drive" else context.source(item) for item in params.inputs]
    return Selector(read_source(context, params.by), inputs)  # type: ignore[arg-type]


class EColi:
    """Powers' E. coli reorganisation as an output: keep the output while |error| falls.

    Each step compares ``|drive|`` (``|gain * error|``) with the step before.
    When it has not fallen for ``patience`` steps in a row, the output jumps to a
    new value drawn uniformly from ``[low, high]`` and the count starts again.
    Draws come from the context's generator, seeded from the episode's seed, so
    an episode replays exactly.
    """

    __slots__ = ("rng_of", "low", "high", "patience", "start", "rng", "value", "previous",
                 "stalled")

    def __init__(self, rng_of: Callable[[], np.random.Generator], low: float, high: float,
                 patience: int, start: float | None) -> None:
        self.rng_of, self.low, self.high = rng_of, low, high
        self.patience, self.start = patience, start
        self.reset()

    def __call__(self, drive: float) -> float:
        size = abs(drive)
        if size < self.previous:
            self.stalled = 0
        else:
            self.stalled += 1
            if self.stalled >= self.patience:
                self.value = float(self.rng.uniform(self.low, self.high))
                self.stalled = 0
        self.previous = size
        return self.value

    def reset(self) -> None:
        self.rng = self.rng_of()
        self.value = (self.start if self.start is not None
                      else float(self.rng.uniform(self.low, self.high)))
        self.previous = math.inf
        self.stalled = 0


class EColiParams(_BuiltinParams):
    low: float = Field(description="Lowest output a jump can draw.")
    high: float = Field(description="Highest output a jump can draw.")
    patience: int = Field(10, ge=1, description="Steps in a row without |error| falling "
                          "before a jump.")
    start: float | None = Field(None, description="Output at the start of an episode "
                                "(null: drawn like a jump).")

    @model_validator(mode="after")
    def _low_below_high(self) -> EColiParams:
        if not self.low < self.high:
            raise ValueError(f"ecoli needs low < high, got low {self.low:g}, high {self.high:g}")
        return self


def builtin_functions() -> FunctionRegistry:
    """A new registry holding the built-in output functions."""
    registry = FunctionRegistry()
    for entry in (
        OutputFunctionEntry("proportional", "gain*error, optionally clipped to `limit`.",
                            ProportionalParams, lambda p, c: Proportional(*_bounds(p.limit))),
        OutputFunctionEntry("limit", "clip(gain*error, limit).", LimitParams,
                            lambda p, c: Limit(*p.limit)),
        OutputFunctionEntry("integrator", "v += gain*error each step, clipped to `limit`.",
                            IntegratorParams, lambda p, c: Integrator(*_bounds(p.limit))),
        OutputFunctionEntry("leaky_integrator", "v += (gain*error - v) / slow: a first-order "
                            "lag (Powers' slowing factor).", LeakyIntegratorParams,
                            lambda p, c: LeakyIntegrator(p.slow, *_bounds(p.limit))),
        OutputFunctionEntry("sign", "-1, 0 or +1 of gain*error, 0 inside the dead band.",
                            SignParams, _sign),
        OutputFunctionEntry("latch", "sample-and-hold: keeps a value, takes gain*error as the "
                            "new one (or `sample`'s value) when the `trigger` signal rises.",
                            LatchParams, _latch),
        OutputFunctionEntry("cycle", "steps through `values`, one per `period` of gain*error "
                            "(wrapping round): a schedule.", CycleParams,
                            lambda p, c: Cycle(p.period, p.values)),
        OutputFunctionEntry("choose", "the index of the option with the best score (at least "
                            "`minimum`, else `default`), kept while `keep_while` or its score "
                            "holds.", ChooseParams, _choose),
        OutputFunctionEntry("selector", "passes input number round(`by`) of `inputs`.",
                            SelectorParams, _selector),
        OutputFunctionEntry("ecoli", "Powers' E. coli reorganisation: keeps the output while "
                            "|error| falls; after `patience` steps without a fall, jumps to a "
                            "random value in [low, high] (seeded by the episode).", EColiParams,
                            lambda p, c: EColi(c.rng, p.low, p.high, p.patience, p.start)),
    ):
        registry.register(entry)
    return registry


# --- input transforms -----------------------------------------------------------

def _signum(value: float) -> float:
    return float(value > 0) - float(value < 0)


TRANSFORMS: dict[str, tuple[str, Callable[[float], float] | None]] = {
    "none": ("the weighted sum itself", None),
    "abs": ("its absolute value", abs),
    "sign": ("-1, 0 or +1", _signum),
}
"""Input transforms by name: a summary and the function applied last (``None``: identity)."""
