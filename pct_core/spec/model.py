"""The YAML hierarchy format, as pydantic models.

These models are the single source of truth for the format: validation, the
published JSON Schema (``pct schema``) and ``docs/spec.md`` are all derived
from them. Every field's ``description`` is user documentation.

Only structure and types are checked here; cross-references (plugin and signal
names, which unit feeds which, the environment's actions) are checked in
:mod:`pct_core.binding.check`, which knows the installed plugins.
"""

from __future__ import annotations

from typing import Annotated, Any, ClassVar, Literal

from pydantic import (
    BaseModel,
    BeforeValidator,
    ConfigDict,
    Field,
    ValidationError,
    field_serializer,
    field_validator,
    model_validator,
)
from pydantic_core import InitErrorDetails

from pct_core.spec import switches

NAME_PATTERN = r"^[A-Za-z_][A-Za-z0-9_]*$"
UnitName = Annotated[str, Field(pattern=NAME_PATTERN)]

SPEC_NAME_PATTERN = r"^[A-Za-z0-9_-][A-Za-z0-9_.-]{0,63}$"
"""A spec's ``name``: it names files and directories (the default ``pct eval --out``)."""

PATTERN_MEANINGS = {
    NAME_PATTERN: "letters, digits and _, not starting with a digit",
    SPEC_NAME_PATTERN: "1 to 64 letters, digits, -, _ and ., not starting with .",
}
"""What each name pattern allows, in words, for error messages."""

MAX_FRAMESKIP = 64
"""Most emulator frames per step: a step of 64 frames is already over a second of game time."""
MAX_EPISODE_FRAMES = 10_000_000
"""Most emulator frames an episode may be capped at: about 46 hours of game time at 60 frames/s
(the usual cap is 108,000: 30 minutes); ALE's own frame counter is a 32-bit int."""
MAX_EPISODES = 100_000
MAX_SEED = 2**32 - 1
"""Seeds are 0..2^32-1, the range every random generator (numpy's included) accepts."""
MAX_GAME_SETTING = 255
"""Largest game mode or difficulty number (ALE checks which ones the game has)."""

TransformName = Literal["none", "abs", "sign"]

SHORT_FORMS = {
    "ReferenceInput": "a number",
    "ReorganisationErrorWeight": "a number",
    "ReorganisationOverLimit": "a number",
    "PerceptionInput": "a signal name",
    "OutputSpec": "an output function name",
}
"""Models that a YAML file may also write in a short form (see their "before" validators)."""


class StrictModel(BaseModel):
    """Unknown keys are errors; values are not coerced; a spec, once validated, cannot change.

    Strict: a number must be written as a number (an integer is accepted where a
    number is expected), a boolean as ``true``/``false``, a string as a string; the
    string ``"0.5"`` is not a number. NaN and infinities are refused.
    """

    model_config = ConfigDict(extra="forbid", frozen=True, strict=True, allow_inf_nan=False)


class EnvKwargs(StrictModel):
    """Arguments passed to ``gymnasium.make``. Unset keys keep the environment id's defaults."""

    obs_type: Literal["rgb", "grayscale"] | None = Field(
        None, description="Observation the perception receives: an RGB (210, 160, 3) or grayscale "
        "(210, 160) frame. RAM observations are not offered: agents perceive pixels.")
    frameskip: int | None = Field(None, ge=1, le=MAX_FRAMESKIP,
                                  description="Emulator frames per step (64 frames are over a "
                                  "second of game time).")
    repeat_action_probability: float | None = Field(
        None, ge=0.0, le=1.0, description="Sticky actions: probability that the previous action "
        "repeats instead of the chosen one (0.25 in Machado et al. 2018).")
    full_action_space: bool | None = Field(
        None, description="Use all 18 Atari actions instead of the game's minimal set.")
    max_num_frames_per_episode: int | None = Field(
        None, ge=1, le=MAX_EPISODE_FRAMES, description="Emulator frame cap per episode; "
        "reaching it truncates the episode.")
    mode: int | None = Field(None, ge=0, le=MAX_GAME_SETTING, description="Game mode (ALE).")
    difficulty: int | None = Field(None, ge=0, le=MAX_GAME_SETTING,
                                   description="Game difficulty switch (ALE).")


class EnvSpec(StrictModel):
    """The game environment the hierarchy is written for.

    Its frameskip (``kwargs.frameskip``, else the id's default: 1 for ``*NoFrameskip-v4``, 4 for
    ``ALE/*-v5``) is the one `pct eval` expects: a protocol that plays another frameskip is
    refused, naming the spec beside this one that fits, unless ``--force``.
    """

    id: str = Field(description="A registered gymnasium id, e.g. `BreakoutNoFrameskip-v4` or "
                    "`ALE/Pong-v5`.")
    kwargs: EnvKwargs = Field(default_factory=EnvKwargs, description="Keyword arguments for "
                              "`gymnasium.make`.")
    frameskips: list[Annotated[int, Field(ge=1, le=MAX_FRAMESKIP)]] | None = Field(
        None, min_length=1, description="The frameskips the hierarchy is written for, e.g. "
        "`[1, 4]` for one spec that plays both the paper (frameskip 1) and the machado "
        "(frameskip 4) protocol; `pct eval` refuses a protocol of another frameskip. Default: "
        "the environment's own frameskip.")

    @model_validator(mode="after")
    def _frameskips_distinct(self) -> EnvSpec:
        if self.frameskips is not None and len(set(self.frameskips)) != len(self.frameskips):
            raise ValueError(f"frameskips must be distinct, got {self.frameskips}")
        return self


class PerceptionPluginSpec(StrictModel):
    """Which perception plugin turns frames into signals, and its parameters."""

    plugin: str = Field(description="Name of a perception provider (see `pct plugins`).")
    params: dict[str, Any] = Field(default_factory=dict, description="The provider's parameters; "
                                   "checked against the provider's own model (see `pct plugins`).")


class PerceptionInput(StrictModel):
    """A unit's input function: ``transform(sum(weight * signal) + sum(weight * perception) + bias)``.

    Written as a signal name (``perception: paddle_x``), as a mapping, or as a
    number (a constant perception: the unit's error is then its reference minus
    that number, for a unit that only shapes a reference for the units below,
    e.g. clips or holds it). ``units`` makes a perceptual hierarchy: the unit
    perceives a weighted sum of other units' perceptions of this step
    (perceptions are computed bottom-up, before any comparator; see docs/graph.md).
    """

    doc_example: ClassVar[str] = """
A perceptual hierarchy (from `docs/examples/graph/breakout-graph.yaml`): `gap` perceives the
paddle's offset from the landing point, and `distance` and `position` perceive `gap`'s
perception instead of repeating its input function:

```yaml
units:
  gap:      {perception: {signals: {paddle_x: 1.0, landing_x: -1.0}}, gain: 0.0}
  distance: {perception: {units: {gap: 1.0}}, reference: 0, gain: 0.5}
  position: {perception: {units: {gap: 1.0}}, reference: {unit: direction}}
```

`pct draw` of it (trimmed; thin arrows carry perceptions, thick ones references):

```mermaid
flowchart TD
  unit_gap("<b>gap</b><br/>level 1<br/>p = paddle_x - landing_x")
  unit_distance("<b>distance</b><br/>level 1<br/>p = gap.p<br/>r = 0")
  unit_direction("<b>direction</b><br/>level 2<br/>p = paddle_vx")
  unit_position("<b>position</b><br/>level 3<br/>p = gap.p<br/>r = direction.out")
  signal_paddle_x(["<b>paddle_x</b>"]) --> unit_gap
  signal_landing_x(["<b>landing_x</b>"]) --> unit_gap
  unit_gap -->|perception| unit_distance
  unit_gap -->|perception| unit_position
  unit_distance ==>|reference| unit_direction
  unit_direction ==>|reference| unit_position
```
"""

    signals: dict[str, float] = Field(
        default_factory=dict, description="Signal name -> weight. Names come from the "
        "perception plugin, or `press_rate` (the actuator's own signed press rate, -1..1), or "
        "`press_rate_<axis>` (one axis's, for an actuator with `axes`), or `episode_step` "
        "(the control steps since the episode began), or `episode_frame` (the emulator frames "
        "since then: episode_step times the frameskip).")
    units: dict[str, float] = Field(
        default_factory=dict, description="Unit name -> weight: other units' perceptions of "
        "this step, summed like signals.")
    bias: float = Field(0.0, description="Constant added to the weighted sum.")
    transform: TransformName = Field("none", description="Applied last: `abs` or `sign` of the sum.")

    @model_validator(mode="before")
    @classmethod
    def _from_signal_name(cls, value: Any) -> Any:
        if isinstance(value, str):
            return {"signals": {value: 1.0}}
        if isinstance(value, (int, float)) and not isinstance(value, bool):
            return {"bias": value}
        return value

    @model_validator(mode="after")
    def _something_perceived(self) -> PerceptionInput:
        if not self.signals and not self.units and "bias" not in self.model_fields_set:
            raise ValueError("give signals or units (or both) to perceive, or a number (a "
                             "constant perception)")
        return self


class ReferenceInput(StrictModel):
    """Where a unit's reference comes from: one source, or a weighted sum of several.

    Written as a number (a constant), or as ``{unit: NAME}`` (the output of that
    unit, the usual case below the top), or ``{signal: NAME}`` (a plugin signal
    used as a set-point: stands for a higher system that is not modelled as units).
    Fan-in, like an input function: ``{units: {aim: 1.0, b: -0.5}, signals:
    {landing_x: 1.0}, value: 3}`` is ``3 + aim - 0.5*b + landing_x``; units'
    outputs are those of this step. ``scale`` and ``offset`` apply last, to any form.
    """

    doc_example: ClassVar[str] = """
Fan-in (from `hierarchies/breakout.yaml`): the top of the shared tree wants the paddle at the
landing point minus the contact offset that the `aim` unit above it chose:

```yaml
  distance:
    perception: paddle_x
    reference: {signals: {landing_x: 1.0}, units: {aim: -1.0}}
```

`pct draw hierarchies/breakout.yaml` (trimmed to these units):

```mermaid
flowchart TD
  unit_choice("<b>choice</b><br/>level 3<br/>out: selector inputs 3")
  unit_aim("<b>aim</b><br/>level 4<br/>out: latch trigger final_descent")
  unit_distance("<b>distance</b><br/>level 5<br/>p = paddle_x<br/>r = -aim.out + landing_x")
  signal_landing_x(["<b>landing_x</b>"])
  unit_choice ==>|reference| unit_aim
  unit_aim ==>|reference x-1| unit_distance
  signal_landing_x ==>|reference| unit_distance
```
"""

    value: float | None = Field(None, description="A constant reference, or the constant term "
                                "of a sum.")
    unit: str | None = Field(None, description="The unit whose output is this reference.")
    signal: str | None = Field(None, description="A perception signal used as the reference.")
    units: dict[str, float] = Field(default_factory=dict, description="Fan-in: unit name -> "
                                    "weight of its output in the sum.")
    signals: dict[str, float] = Field(default_factory=dict, description="Fan-in: signal name -> "
                                      "weight in the sum.")
    scale: float = Field(1.0, description="Multiplies the unit output, signal or sum.")
    offset: float = Field(0.0, description="Added after scaling.")

    @model_validator(mode="before")
    @classmethod
    def _from_number(cls, value: Any) -> Any:
        if isinstance(value, (int, float)) and not isinstance(value, bool):
            return {"value": value}
        return value

    @model_validator(mode="after")
    def _sources_fit(self) -> ReferenceInput:
        if self.units or self.signals:
            single = [k for k in ("unit", "signal") if getattr(self, k) is not None]
            if single:
                raise ValueError(f"a sum takes units: and signals: mappings, not {single[0]}: "
                                 f"(write {single[0]}s: {{{getattr(self, single[0])}: 1.0}})")
            return self
        given = [k for k in ("value", "unit", "signal") if getattr(self, k) is not None]
        if len(given) != 1:
            raise ValueError("give exactly one of value, unit, signal, or a sum of units, "
                             "signals and value" + (f" (got: {', '.join(given)})" if given else ""))
        return self

    @property
    def is_sum(self) -> bool:
        """Written as a fan-in sum (``units:`` / ``signals:``) rather than one source."""
        return bool(self.units or self.signals)

    def unit_weights(self) -> dict[str, float]:
        """Every unit this reference reads, with its weight."""
        return {self.unit: 1.0} if self.unit is not None else dict(self.units)

    def signal_weights(self) -> dict[str, float]:
        """Every signal this reference reads, with its weight."""
        return {self.signal: 1.0} if self.signal is not None else dict(self.signals)


class OutputSpec(BaseModel):
    """The output function applied to ``gain * error``: a name and that function's parameters.

    Written as a name (``output: integrator``) or as ``{function: NAME, ...}``
    with the function's own keys beside ``function`` (see "Output functions"
    below). The names and parameters come from the function registry
    (:mod:`pct_core.control.functions`), which plugins can extend; they are
    checked with the installed plugins, like signal names.
    """

    model_config = ConfigDict(extra="allow", frozen=True, strict=True, allow_inf_nan=False)

    function: str = Field("proportional", description="The output function's name; its "
                          "parameters sit beside it (see Output functions).")

    @model_validator(mode="before")
    @classmethod
    def _from_function_name(cls, value: Any) -> Any:
        if isinstance(value, str):
            return {"function": value}
        return value

    @property
    def params(self) -> dict[str, Any]:
        """The keys beside ``function``: the function's parameters, not yet validated."""
        return dict(self.model_extra or {})

    # The 0.1 attributes, kept for code that reads them: the parameter as written, or its default.
    @property
    def limit(self) -> tuple[float, float] | None:
        limit = self.params.get("limit")
        return tuple(limit) if limit is not None else None  # type: ignore[return-value]

    @property
    def slow(self) -> float | None:
        return self.params.get("slow")

    @property
    def dead_band(self) -> float:
        return self.params.get("dead_band", 0.0)


class UnitSpec(StrictModel):
    """One control unit: error = reference - perception; output = f(gain * error).

    Or a switch (``switch:``), which only routes a choice or compares: see
    :mod:`pct_core.spec.switches`.
    """

    description: str = Field("", description="What the unit controls, for people and drawings.")
    switch: None = Field(None, description="Instead of perception, reference, gain and output: "
                         "a unit that only routes a choice, `{function: choose|selector, ...}` "
                         "with that function's keys, or compares, `{compare: INPUT, above: X}` "
                         "(+1 above X, -1 below, 0 at X) or `below: X` (+1 below). It plays as "
                         "the unit it stands for (perception 0 and that output; or output sign "
                         "of the threshold minus the input, gain -1 for above) and is drawn as "
                         "a switch.")
    kind: Literal["switch"] | None = Field(None, description="`switch` for a unit written as a "
                                           "switch (set when it is loaded; left out of the spec "
                                           "hash).")
    perception: PerceptionInput = Field(description="The input function.")
    reference: ReferenceInput = Field(default_factory=lambda: ReferenceInput(value=0.0),
                                      description="The reference (default: constant 0).")
    gain: float = Field(1.0, description="The gain k multiplying the error.")
    output: OutputSpec = Field(default_factory=OutputSpec, description="The output function.")

    @model_validator(mode="before")
    @classmethod
    def _from_switch(cls, value: Any) -> Any:
        if isinstance(value, dict) and value.get("switch") is not None:
            return switches.unit_data(value)
        return value


class LaunchSpec(StrictModel):
    """Pressing an action while a signal says a ball must be launched or served.

    While the `when` signal is > 0.5 the actuator presses `action` on one step in
    `every` and the neutral action (or `between`) on the others; it ignores the drive, resets the
    press count, and lets `press_rate` decay towards 0 (launch presses are not
    counted as presses). A perception without launch helpers (`pct plugins` shows
    them) plays without launching unless `when` and `action` are set here.
    """

    enabled: bool = Field(True, description="Set false to never launch. Launching happens only "
                          "if the plugin offers a launch action and signal, or `when` and "
                          "`action` are set.")
    action: str | None = Field(None, description="Action meaning to press (default: the "
                               "plugin's launch action, e.g. FIRE).")
    when: str | None = Field(None, description="Signal that is > 0.5 while a launch is needed "
                             "(default: the plugin's launch signal).")
    every: int = Field(2, ge=1, description="Press on one step in `every` (1 = hold), the "
                       "neutral action on the others; a held button does not re-trigger in "
                       "some games.")
    between: str | None = Field(None, description="Action meaning pressed on the other "
                                "steps (default: the neutral action): e.g. FIRE, which "
                                "releases the plunger that DOWN pulls in Video Pinball.")


def _press_limit_not_one(press_limit: int) -> None:
    if press_limit == 1:
        raise ValueError("press_limit 1 would never press; use 0 (no limit) or >= 2")


class AxisSpec(StrictModel):
    """One axis of a several-axis actuator: one unit's output pressed in one or two directions.

    Each step the axis has its own dead band and button-press integrator (as the
    one-axis actuator); the pressed directions of all axes are combined into the
    one action whose meaning is their combination (``UP`` + ``RIGHT`` + ``FIRE``
    = ``UPRIGHTFIRE``). An axis with only ``positive`` (e.g. fire) is pressed
    while its drive is above ``dead_band``.
    """

    input: str = Field(description="Unit whose output drives this axis.")
    positive: str = Field(description="Action meaning for a drive above `dead_band`: `RIGHT`, "
                          "`LEFT`, `UP`, `DOWN` or `FIRE` (or a combination such as `UPRIGHT`).")
    negative: str | None = Field(None, description="Action meaning for a drive below "
                                 "`-dead_band`; none for a one-direction axis such as fire.")
    dead_band: float = Field(0.0, ge=0.0, description="|drive| at or below this presses nothing "
                             "on this axis.")
    dead_band_signals: dict[str, float] = Field(
        default_factory=dict, description="Signals that move this axis's dead band each step: "
        "the band is `dead_band` + the sum of weight * signal (e.g. `{paddle_width: 0.025}`), "
        "and 0 where that sum is negative.")
    dead_band_units: dict[UnitName, float] = Field(
        default_factory=dict, description="Units whose outputs move this axis's dead band each "
        "step, as `dead_band_signals` do: weight * the unit's output this step is added to the "
        "band (e.g. a unit that widens it while there is time to let the paddle settle).")
    press_limit: int = Field(0, ge=0, description="Button-press integrator limit of this axis: "
                             "presses in a row before one release step (0 = no limit; 1 is not "
                             "allowed).")
    press_rate_slow: float = Field(4.0, ge=1.0, description="Time constant (steps) of this "
                                   "axis's `press_rate_<axis>` signal.")

    @model_validator(mode="after")
    def _press_limit_not_one(self) -> AxisSpec:
        _press_limit_not_one(self.press_limit)
        return self


ONE_AXIS_KEYS = ("input", "positive", "negative", "neutral", "dead_band", "dead_band_signals",
                 "dead_band_units", "press_limit", "press_rate_slow")
"""The keys of the one-axis form; with ``axes`` they are written inside each axis instead."""


class ActuatorSpec(StrictModel):
    """Turns the bottom unit's output (or several units' outputs) into a discrete action.

    **One axis** (``positive``, ``negative``, ...): each step the drive is the
    input unit's output; inside ``dead_band`` the neutral action is pressed;
    otherwise the positive or negative action. The button-press integrator
    counts consecutive presses; when the count reaches ``press_limit`` that step
    is released (neutral) and the count resets, which caps the press rate at
    (press_limit - 1) / press_limit.

    **Several axes** (``axes``): each axis is driven by its own unit with its
    own dead band and integrator, and the pressed directions are combined into
    the action whose meaning is the combination (``UPRIGHTFIRE``, ``LEFTFIRE``,
    ``NOOP`` when nothing is pressed). Every combination the axes can ask for
    must be one of the game's actions. While a launch is needed the launch
    action overrides every axis (as in the one-axis form).
    """

    input: str | None = Field(None, description="Unit whose output drives the buttons "
                              "(default: the last unit).")
    positive: str | None = Field(None, description="Action meaning for a positive drive, e.g. "
                                 "RIGHT (required unless `axes` is given).")
    negative: str | None = Field(None, description="Action meaning for a negative drive, e.g. "
                                 "LEFT (required unless `axes` is given).")
    neutral: str = Field("NOOP", description="Action meaning inside the dead band.")
    dead_band: float = Field(0.0, ge=0.0, description="|drive| at or below this presses neutral.")
    dead_band_signals: dict[str, float] = Field(
        default_factory=dict, description="Signals that move the dead band each step: the band "
        "is `dead_band` + the sum of weight * signal (e.g. `{paddle_width: 0.025}` for a band "
        "that grows with the paddle), and 0 where that sum is negative.")
    dead_band_units: dict[UnitName, float] = Field(
        default_factory=dict, description="Units whose outputs move the dead band each step, as "
        "`dead_band_signals` do: weight * the unit's output this step is added to the band "
        "(e.g. a unit that widens it while there is time to let the paddle settle).")
    press_limit: int = Field(0, ge=0, description="Button-press integrator limit: presses in a "
                             "row before one release step (0 = no limit; 1 is not allowed).")
    press_rate_slow: float = Field(4.0, ge=1.0, description="Time constant (steps) of the "
                                   "`press_rate` signal: a leaky average of the signed presses.")
    axes: dict[UnitName, AxisSpec] | None = Field(
        None, min_length=1, description="Several axes instead of the one-axis keys above, by "
        "name (e.g. `horizontal`, `vertical`, `fire`); each offers its press rate as the signal "
        "`press_rate_<name>`, and `press_rate` is the first axis's.")
    launch: LaunchSpec = Field(default_factory=LaunchSpec, description="Ball launch / serve.")

    doc_example: ClassVar[str] = """
Two axes (from `docs/examples/space_invaders/space_invaders.yaml`): the `move` unit drives
RIGHT / LEFT, the `aligned` unit drives FIRE, and each step their buttons combine into one
of the game's actions (`RIGHTFIRE`, `LEFTFIRE`, `FIRE`, `RIGHT`, `LEFT`, `NOOP`):

```yaml
actuator:
  axes:
    horizontal: {input: move, positive: RIGHT, negative: LEFT, dead_band: 0.05, press_rate_slow: 3}
    fire: {input: aligned, positive: FIRE, press_limit: 3}
  launch: {enabled: false}
```

`pct draw` of it (trimmed):

```mermaid
flowchart TD
  unit_move("<b>move</b><br/>p = press_rate_horizontal")
  unit_aligned("<b>aligned</b><br/>p = abs(cannon_x - invader_x)<br/>r = 3")
  actuator["<b>actuator</b><br/>horizontal: + RIGHT - LEFT, dead band 0.05<br/>fire: + FIRE, dead band 0  press limit 3<br/>pressed buttons combine into one action"]
  env[/"<b>ALE/SpaceInvaders-v5</b><br/>the game (ALE)"/]
  unit_move ==>|horizontal| actuator
  unit_aligned ==>|fire| actuator
  actuator -->|action| env
```
"""

    @model_validator(mode="after")
    def _one_form(self) -> ActuatorSpec:
        if self.axes is not None:
            given = [key for key in ONE_AXIS_KEYS if key in self.model_fields_set]
            if given:
                raise ValueError(f"with axes, write {', '.join(given)} inside each axis, "
                                 "not beside axes")
            return self
        missing = [key for key in ("positive", "negative") if getattr(self, key) is None]
        if missing:
            raise ValidationError.from_exception_data(type(self).__name__, [
                InitErrorDetails(type="missing", loc=(key,), input={}) for key in missing])
        _press_limit_not_one(self.press_limit)
        return self

    def axis_specs(self, default_input: str) -> dict[str, AxisSpec]:
        """The axes, by name; the one-axis form is one axis named ``press`` (signal ``press_rate``).

        ``default_input`` is the unit that drives a one-axis actuator without ``input``.
        """
        if self.axes is not None:
            return dict(self.axes)
        return {ONE_AXIS_NAME: AxisSpec(
            input=self.input or default_input, positive=self.positive, negative=self.negative,
            dead_band=self.dead_band, dead_band_signals=dict(self.dead_band_signals),
            dead_band_units=dict(self.dead_band_units),
            press_limit=self.press_limit,
            press_rate_slow=self.press_rate_slow)}


ONE_AXIS_NAME = "press"
"""The name of the one axis of the one-axis form (its press rate is only ``press_rate``)."""


class RunSpec(StrictModel):
    """Defaults for `pct run`; command-line options override them."""

    episodes: int = Field(1, ge=1, le=MAX_EPISODES, description="Episodes to play.")
    seed: int = Field(0, ge=0, le=MAX_SEED, description="Seed of the first episode; episode i "
                      "uses seed + i.")
    max_frames: int | None = Field(None, ge=1, le=MAX_EPISODE_FRAMES, description="Stop an "
                                   "episode after this many emulator frames (none: play to game "
                                   "over or the env's cap).")
    noop_max: int = Field(0, ge=0, le=1000, description="Up to this many random no-op steps at "
                          "the start of each episode, drawn from the episode's seed (30 in the "
                          "DQN/paper protocol).")


class TuneRange(StrictModel):
    """The range `pct tune` searches for one numeric parameter (see docs/tuning.md)."""

    low: float = Field(allow_inf_nan=False, description="Smallest value tried.")
    high: float = Field(allow_inf_nan=False, description="Largest value tried (> low).")
    log: bool = Field(False, description="Search the logarithm of the value (needs low > 0): "
                      "for gains and other scale parameters.")

    @model_validator(mode="after")
    def _ordered(self) -> TuneRange:
        if not self.low < self.high:
            raise ValueError(f"low must be < high, got low {self.low:g}, high {self.high:g}")
        if self.log and self.low <= 0:
            raise ValueError(f"log needs low > 0, got low {self.low:g}")
        return self


class ReorganiseBounds(StrictModel):
    """The range one kind of parameter may take while it reorganises."""

    low: float = Field(description="Smallest value (of |gain|, of a limit's half-width; a "
                       "weight's own value).")
    high: float = Field(description="Largest value (> low).")

    @model_validator(mode="after")
    def _ordered(self) -> ReorganiseBounds:
        if not self.low < self.high:
            raise ValueError(f"low must be < high, got low {self.low:g}, high {self.high:g}")
        return self


class ReorganisationParameters(StrictModel):
    """Which parameters of each reorganising unit may change, and their bounds.

    ``gain`` and ``limit`` move on a logarithmic scale (a step changes them by a factor), their
    sign kept; ``weights`` move on a linear scale. Give at least one.
    """

    gain: ReorganiseBounds | None = Field(
        None, description="Bounds of |gain| (both > 0); the gain keeps its sign, so a unit whose "
        "gain is 0 cannot reorganise it.")
    limit: ReorganiseBounds | None = Field(
        None, description="Bounds of the half-width of the output `limit` (both > 0); the "
        "limit's centre is kept. Only for `proportional`, `limit`, `integrator` and "
        "`leaky_integrator` units with a `limit`.")
    weights: ReorganiseBounds | None = Field(
        None, description="Bounds of each weight of the unit's perception `signals` (its input "
        "function): a unit may find which inputs co-vary with what it controls. A signal "
        "written with weight 0 is a candidate input: it adds nothing to the perception until "
        "the walk moves its weight.")

    @model_validator(mode="after")
    def _something(self) -> ReorganisationParameters:
        for key in ("gain", "limit"):
            bounds = getattr(self, key)
            if bounds is not None and bounds.low <= 0:
                raise ValueError(f"{key} bounds must be > 0 (they bound a magnitude), got low "
                                 f"{bounds.low:g}")
        if self.gain is None and self.limit is None and self.weights is None:
            raise ValueError("give at least one of gain, limit, weights")
        return self


class ReorganisationGate(StrictModel):
    """When the running measure of a reorganisation is updated: on the steps where one input is
    above (or below) a threshold, e.g. ``{signal: steps_to_landing, below: 1.5}`` (the steps
    the ball reaches the paddle's row) or ``{unit: near, above: 0.5}`` (a switch's output).

    The input is written as a reference is: ``signal: NAME`` (a perception signal), ``unit:
    NAME`` (a unit's output of this step, e.g. a switch's +1/-1), or a weighted sum
    ``signals: {...}`` / ``units: {...}``; the threshold as a comparison switch writes it. The
    gate reads no score, reward or life count (the reorganiser never sees them), only what
    the hierarchy perceives and computes.
    """

    signal: str | None = Field(None, description="A perception signal compared with the "
                               "threshold.")
    unit: str | None = Field(None, description="A unit whose output (of this step) is compared "
                             "with the threshold, e.g. a switch's +1 / -1.")
    signals: dict[str, float] = Field(default_factory=dict, description="Instead: signal name "
                                      "-> weight, the weighted sum compared.")
    units: dict[str, float] = Field(default_factory=dict, description="Instead: unit name -> "
                                    "weight of its output in the sum compared.")
    above: float | None = Field(None, allow_inf_nan=False, description="Measure on the steps "
                                "the input is above this.")
    below: float | None = Field(None, allow_inf_nan=False, description="Measure on the steps "
                                "the input is below this (give one of above, below).")
    outside: float = Field(0.0, ge=0.0, le=1.0, allow_inf_nan=False, description="The weight "
                           "of a step the gate keeps closed, against 1 for a step it opens: 0 "
                           "(the default) measures the open steps only; e.g. 0.05 also counts "
                           "every other step's error, at a twentieth of the weight, so the "
                           "measure sees how the units control between the moments the gate "
                           "picks as well. `every` still counts the open steps.")

    @model_validator(mode="after")
    def _one_input_one_threshold(self) -> ReorganisationGate:
        self.source()  # one input, written as a reference is
        sides = [k for k in ("above", "below") if getattr(self, k) is not None]
        if len(sides) != 1:
            raise ValueError("give exactly one of above, below (the threshold)"
                             + (f" (got: {', '.join(sides)})" if sides else ""))
        return self

    def source(self) -> ReferenceInput:
        """The gate's input, as the reference it is written like (ValueError if none or two)."""
        single = [k for k in ("signal", "unit") if getattr(self, k) is not None]
        if self.units or self.signals:
            if single:
                raise ValueError(f"a sum takes units: and signals: mappings, not {single[0]}: "
                                 f"(write {single[0]}s: {{{getattr(self, single[0])}: 1.0}})")
        elif len(single) != 1:
            raise ValueError("give the gate's input: exactly one of signal, unit, or a sum of "
                             "signals and units" + (" (got: signal, unit)" if single else ""))
        return ReferenceInput(unit=self.unit, signal=self.signal, units=self.units,
                              signals=self.signals)

    def opens(self, value: float) -> bool:
        """Whether a step whose input is ``value`` updates the measure."""
        return value > self.above if self.above is not None else value < self.below  # type: ignore[operator]


class ReorganisationSettle(StrictModel):
    """How a `pct reorganise` run's walk settles once it plays well: each episode's ``rate``
    is divided by ``1 + k / episodes``, k a count over the episodes before it: from 0, one
    whose intrinsic error was below ``below`` adds 1, one that was not halves k (rounding
    down).

    A walk whose step shrinks only as its error nears the intrinsic ``reference`` never
    rests where that reference is not reached, so the values it ends with are wherever it
    wandered last. A walk that keeps playing below ``below`` slows down, so it ends on
    values it played well with; one noisy episode above it halves the count, and a few in a
    row (it slipped off) bring back the full rate. Only the run's own intrinsic errors (the
    ``intrinsic_error`` column of ``reorganise.csv``) enter it; an episode that measured no
    step never counts. `pct eval --agent reorganising` plays each episode without a run
    before it, at the full rate.
    """

    below: float = Field(gt=0.0, allow_inf_nan=False, description="An episode counts towards "
                         "settling when its intrinsic error (the `intrinsic_error` column) is "
                         "below this.")
    episodes: float = Field(gt=0.0, le=1000.0, allow_inf_nan=False, description="The number "
                            "of counted episodes (k) that halves the rate: "
                            "rate / (1 + k / episodes).")


class ReorganisationRevert(StrictModel):
    """When an episode of a `pct reorganise` run starts from the walk's best point instead of
    where the last episode ended: when the last episode's intrinsic error was above ``above``
    times the lowest intrinsic error of the episodes so far (the episode ``best.yaml`` keeps).

    A walk that slips off good values onto a plateau (an actuator that never moves, so no
    change of the walk's parameters changes the error) wanders there at random for many
    episodes: there is no gradient to follow off it. Reverting puts it back where it played
    best, and it walks on from there; a run whose last episode it rejects writes the best's
    values to ``learnt.yaml`` too, where the walk goes on from. Only the run's own intrinsic
    errors (the ``intrinsic_error`` column of ``reorganise.csv``) enter it, no score; an
    episode that measured no step is never the best. `pct eval --agent reorganising` plays
    each episode without a run before it, from the spec's values.

    ``below`` goes back only to a best point that was itself good: a walk whose best episode
    so far is on the plateau too (an error below the plateau's by luck, never near the
    reference) would otherwise be put back onto the plateau after every episode, and never
    walk off it.
    """

    above: float = Field(gt=1.0, le=1000.0, allow_inf_nan=False, description="The next "
                         "episode starts from the best episode's values when the last "
                         "episode's intrinsic error was above this many times the best's.")
    below: float | None = Field(None, gt=0.0, allow_inf_nan=False, description="Only a best "
                                "episode whose intrinsic error was below this is gone back to "
                                "(e.g. `settle`'s `below`); default: any best.")


MAX_ERROR_FACTOR = 1000.0
"""The largest factor of a unit's error in a reorganisation's measure."""


class ReorganisationErrorWeight(StrictModel):
    """How much one unit's error counts in a reorganisation's measure: at the steps the gate
    opens (``open``) and at those it keeps closed (``closed``; the gate's ``outside`` weighs
    those steps as a whole, and this factor each unit's share of them). A number is both.

    A measure can then hold different units at different moments: e.g. distance's error at
    contact only (``closed: 0``) beside position's at every step, or a unit's error only
    between the gate's moments (``open: 0``).
    """

    open: float = Field(1.0, ge=0.0, le=MAX_ERROR_FACTOR, allow_inf_nan=False,
                        description="The factor of the unit's error at a step the gate "
                        "opens (every step without a gate).")
    closed: float = Field(1.0, ge=0.0, le=MAX_ERROR_FACTOR, allow_inf_nan=False,
                          description="The factor of the unit's error at a step the gate "
                          "keeps closed (needs the gate's `outside` above 0).")

    @model_validator(mode="before")
    @classmethod
    def _from_number(cls, value: Any) -> Any:
        if isinstance(value, (int, float)) and not isinstance(value, bool):
            if not 0.0 <= value <= MAX_ERROR_FACTOR:  # (named as written, not as `.open`)
                raise ValueError(f"{value!r} is out of range (allowed: 0.0 to "
                                 f"{MAX_ERROR_FACTOR})")
            return {"open": value, "closed": value}
        return value


class ReorganisationOverLimit(ReorganisationErrorWeight):
    """One unit's term in ``over_limit``: the factors of its drive beyond a limit at the steps
    the gate opens and at those it keeps closed (a number is both), and the limit itself: the
    unit's own output limit, or ``limit`` (a drive beyond +-limit; for a unit whose output has
    no limit, e.g. the one the actuator reads, whose drive only matters beyond its dead band).
    """

    limit: float | None = Field(None, gt=0.0, le=1e6, allow_inf_nan=False,
                                description="The drive's limit, +-limit (default: the unit's "
                                "output limit; needed for a unit without one). A measure's "
                                "limit only: the unit's output is not clipped to it.")

    @model_validator(mode="after")
    def _counts_somewhere(self) -> ReorganisationOverLimit:
        if self.open == self.closed == 0.0:
            raise ValueError("both factors are 0, so the term never counts (allowed: a factor "
                             "above 0 at the open or the closed steps)")
        return self


def _units_at_factor_one(value: Any) -> Any:
    """``error_of`` written as a list of units: each unit's error at factor 1."""
    wanted = "expected a list of unit names, or a mapping unit -> factor"
    if isinstance(value, str):
        raise ValueError(f"{wanted}, got the string {value!r} (a list: [{value}])")
    if not isinstance(value, list):
        if not isinstance(value, dict):
            raise ValueError(wanted)
        return value
    if not all(isinstance(name, str) for name in value):
        raise ValueError(wanted)
    if len(set(value)) != len(value):
        raise ValueError(f"the units must be distinct, got {value}")
    return {name: 1.0 for name in value}


ErrorOf = Annotated[dict[UnitName, ReorganisationErrorWeight], BeforeValidator(
    _units_at_factor_one,
    json_schema_input_type=list[UnitName] | dict[UnitName, ReorganisationErrorWeight])]
"""A reorganisation's ``error_of``: unit -> the factors of its error; a list of units, each at
factor 1, is read as that mapping."""


class ReorganisationSpec(StrictModel):
    """Online reorganisation (`pct reorganise`): PCT's own learning, driven by the units' error.

    While the hierarchy plays, each reorganising unit (``units``), or each level (``levels``:
    the level's units together), or all of them as one (``together``), keeps a leaky mean of
    its squared error (or its absolute error: ``measure``). Every ``every`` steps each of them
    takes an e-coli step: its parameters move a little in their current random direction; if
    the measure rose since the last step (with ``tumble: unless_falls``: if it did not fall),
    it first tumbles to a new random direction. The
    step is ``rate * d / (d + error_scale)``, d the error above the intrinsic ``reference``
    (the error: the square root of the measure, or with ``measure: absolute`` the measure
    itself), so it grows with the error and stops at the reference. Nothing else enters
    it: no score, reward or life signal. Ignored by every other command (`pct eval` plays the
    values as written).
    """

    doc_example: ClassVar[str] = """
The four-level tree of `hierarchies/breakout.yaml` reorganising its gains, each unit on its
own (what `benchmarks/reorganise.py` runs; see docs/reorganisation.md):

```yaml
reorganisation:
  units: [distance, direction, position, press]
  parameters:
    gain: {low: 0.005, high: 20.0}
  measure: absolute
  error_scale: 5.0
  leak: 0.02
  every: 50
  rate: 0.1
  seed: 0
```
"""

    units: list[UnitName] | None = Field(
        None, min_length=1, description="The units that reorganise, each on its own measure "
        "and its own random walk.")
    levels: list[Annotated[int, Field(ge=1)]] | None = Field(
        None, min_length=1, description="Instead of `units`: the levels that reorganise, each "
        "level's units on one measure (the sum of their squared errors) and one walk.")
    together: bool = Field(False, description="One measure (the sum of every reorganising "
                           "unit's squared error) and one walk for all of them, instead of one "
                           "per unit or level: for units that cannot feel their own parameters "
                           "while the loop below them is open (an actuator that does not move).")
    parameters: ReorganisationParameters = Field(description="What may change, within which "
                                                 "bounds.")
    error_of: ErrorOf | None = Field(
        None, min_length=1, description="The units whose errors make every walk's measure "
        "(default: each walk's own units). A lower unit's error shrinks when the units above "
        "it ask less of it, so a walk measured on its own units can learn to stop asking; "
        "measured on the top unit's error (e.g. `[distance]`), it is driven by how well the "
        "hierarchy controls what it controls in the end. Instead of a list, a mapping of unit "
        "-> the factor of its error in the measure: a number, or `{open: F, closed: F}` for "
        "the steps the gate opens and those it keeps closed (e.g. `{distance: {closed: 0}, "
        "press: {open: 0}}`: distance's error at the gate's moments, press's between them).")
    over_limit: dict[UnitName, ReorganisationOverLimit] | None = Field(
        None, min_length=1, description="Units whose drive beyond a limit adds to every "
        "walk's measure: unit -> factor, or `{open: F, closed: F, limit: L}`. A unit's drive is "
        "its gain times its error; the part of it beyond the limit, in half-widths of the limit "
        "(0 inside it), times the factor, counts beside the errors at the measured steps "
        "(squared under `measure: squared`; `open` / `closed` as in `error_of`). The limit is "
        "the unit's output limit (`proportional` or `limit` with a `limit`), or `limit`: "
        "+-L, for a unit without one. A unit pushing past its limit asks for what its output "
        "cannot give, and more of its gain changes nothing it does: without this term a walk "
        "among gains that saturate their units sees the same error everywhere (a plateau), "
        "with it the saturated gains measure higher. The actuator's unit has no limit, but a "
        "drive far beyond its dead band presses as one just beyond it: `limit` there is a few "
        "dead bands.")
    measure: Literal["squared", "absolute"] = Field(
        "squared", description="What the running measure averages: each unit's squared error "
        "(`squared`), or its absolute value (`absolute`: less ruled by the large errors of a "
        "reference that jumps, e.g. a new landing point).")
    leak: float = Field(0.02, gt=0.0, le=1.0, description="Leak of the running measure, per "
                        "step: measure += leak * (error term - measure) (1/leak steps is its "
                        "memory).")
    every: int = Field(50, ge=1, le=MAX_EPISODE_FRAMES, description="Measured steps (every "
                       "step, or with `gate` the steps it opens) between two e-coli steps.")
    rate: float = Field(0.05, ge=0.0, le=10.0, description="Largest step, in the parameters' "
                        "scale (log for gain and limit: 0.05 is about 5%; linear for weights).")
    error_scale: float = Field(1.0, gt=0.0, description="The error (rms, or mean absolute) "
                               "above `reference` at which the step is half of `rate`.")
    reference: float = Field(0.0, ge=0.0, description="The intrinsic reference: the error (rms, "
                             "or mean absolute) the walk rests at. Only the error above it "
                             "drives the step, so a group whose error has come down to it stops "
                             "changing (0: every error drives it).")
    seed: int = Field(0, ge=0, le=MAX_SEED, description="Seed of the random directions "
                      "(`pct reorganise --seed` overrides it).")
    gate: ReorganisationGate | None = Field(
        None, description="Update the running measure only on the steps this gate opens (an "
        "input above or below a threshold), e.g. `{signal: steps_to_landing, below: 1.5}`: the "
        "walk then sees the error at the moments that matter, not its mean over every step. "
        "`every` counts these steps. Default: every step.")
    tumble: Literal["rises", "unless_falls"] = Field(
        "rises", description="When a walk tumbles to a new random direction: when its measure "
        "rose since its last step (`rises`), or whenever it did not fall (`unless_falls`, "
        "Powers' E. coli: a flat measure is no progress either). Under `rises` a measure that "
        "stays exactly the same keeps one heading until a bound stops it; `unless_falls` "
        "tumbles at every such step. A measure that moves with the game while the walk's "
        "parameters change nothing (Pong's gated error while the paddle stands still rises "
        "every other step) tumbles alike under both. The step size is the same.")
    at_bounds: Literal["clip", "reflect"] = Field(
        "clip", description="What a step does that would take a parameter past its bounds: "
        "`clip` stops the value at the bound (the walk may then slide along it; a step the "
        "bounds stop entirely draws a new heading), `reflect` bounces it back inside by as "
        "much as it overshot and turns that component of the heading back, so a walk whose "
        "measure is flat (a plateau) is not pinned at a bound.")
    settle: ReorganisationSettle | None = Field(
        None, description="Slow the walk down while it plays well: each "
        "episode of `pct reorganise` steps at `rate / (1 + k / episodes)`, k counting the "
        "episodes before it whose intrinsic error was below `below` (one above halves k). "
        "Default: every episode at the full rate.")
    revert: ReorganisationRevert | None = Field(
        None, description="Start an episode of `pct reorganise` from the walk's best point "
        "(the values of the episode of lowest intrinsic error so far, as best.yaml) when the "
        "last episode's intrinsic error was above `above` times the best's, instead of where "
        "the last episode ended: a walk that slipped off onto a plateau goes back. Default: "
        "every episode starts where the last ended.")
    walk: Literal["play", "episodes"] = Field(
        "play", description="When the e-coli steps are taken: during play, every `every` "
        "measured steps (`play`, the default), or once between two episodes of `pct "
        "reorganise` (`episodes`): the values stay fixed while an episode plays, and after it "
        "the walk compares that episode's intrinsic error with the error of the episode it "
        "stepped from (keeping its heading if it fell, tumbling if it rose) and steps `rate * "
        "d / (d + error_scale)`. A slower timescale of the same loop: each comparison is of "
        "two whole episodes, not of a few noisy steps. `pct eval --agent reorganising` and "
        "`pct trace --reorganising`, which play one episode, play the values as written.")

    @model_validator(mode="after")
    def _units_or_levels(self) -> ReorganisationSpec:
        given = [key for key in ("units", "levels") if getattr(self, key) is not None]
        if len(given) != 1:
            raise ValueError("give exactly one of units, levels" +
                             (f" (got: {', '.join(given)})" if given else ""))
        for key in given:
            values = getattr(self, key)
            if len(set(values)) != len(values):
                raise ValueError(f"{key} must be distinct, got {values}")
        weights = self.error_weights()
        if weights is not None:
            if not any(o or c for o, c in weights.values()):
                raise ValueError("error_of: every factor is 0, so the measure is always 0")
            split = sorted(n for n, (o, c) in weights.items() if o != c)
            if split and self.gate is None:
                raise ValueError(f"error_of: {', '.join(split)}: open and closed factors "
                                 "differ, but without a gate every step is open: give a gate, "
                                 "or one number")
            if self.gate is not None and self.gate.outside == 0.0 and any(
                    weights[n][1] for n in split):
                raise ValueError("error_of: a closed factor above 0 needs the gate's outside "
                                 "above 0 (at outside 0 no closed step is measured)")
        return self

    @field_serializer("error_of")
    def _error_of_as_written(self, error_of: dict[str, ReorganisationErrorWeight] | None
                             ) -> list[str] | dict[str, float | dict[str, float]] | None:
        """Dumped in its shortest form: a list when every factor is 1 (so a spec written with
        a list before factors existed dumps, and hashes, as it did), else each unit's number,
        or ``{open, closed}`` where they differ."""
        if error_of is None:
            return None
        if all(w.open == w.closed == 1.0 for w in error_of.values()):
            return list(error_of)
        return {name: w.open if w.open == w.closed else {"open": w.open, "closed": w.closed}
                for name, w in error_of.items()}

    def error_weights(self) -> dict[str, tuple[float, float]] | None:
        """``error_of`` as unit -> (factor at an open step, factor at a closed one): 1 each for
        a unit listed, the number twice for a number; None without ``error_of`` (each walk
        measures its own units, each at 1)."""
        if self.error_of is None:
            return None
        return {name: (w.open, w.closed) for name, w in self.error_of.items()}


MAX_HORIZON = 4
"""Most steps a look-ahead searches: the plans scored grow as (follow-up presses)^(horizon-1)."""
RESERVED_CANDIDATE = "active"
"""The name of a look-ahead's own signal (``<name>.active``), not a candidate's."""


class LookaheadSpec(StrictModel):
    """A look-ahead: the core scores candidate presses with a forward model every step.

    The model (registered by a plugin, see `pct plugins`) reads the state the perception
    reports. For each candidate, the core takes the best score over the plans that begin
    with its press this step and go on with any `horizon - 1` presses of `follow` (default:
    the candidates' presses), and writes it into the signal `<name>.<candidate>`; the signal
    `<name>.active` is 1 while the model saw something to score (else every score is 0). A
    `choose` switch then picks among them (docs/plugins.md, "Look-ahead").
    """

    doc_example: ClassVar[str] = """
The chance that Breakout's paddle meets the ball in the next four steps, for resting, RIGHT
and LEFT this step (each then followed by the best three presses: 81 plans, scored in one call
of the model's compiled kernel), picked by a `choose` switch (`hierarchies/breakout-v5.yaml`):

```yaml
lookahead:
  catch:
    model: paddle_response
    candidates: {rest: 0, right: 1, left: -1}
    horizon: 4
    params: {kernel: numba}
units:
  contact:
    switch:
      function: choose
      scores: [-1, {signal: catch.rest}, {signal: catch.right}, {signal: catch.left}]
      enable: {signals: {catch.active: 1.0}, value: -0.5}
```
"""

    model: str = Field(description="Name of a forward model (see `pct plugins`).")
    params: dict[str, Any] = Field(default_factory=dict, description="The model's parameters; "
                                   "checked against the model's own model (see `pct plugins`).")
    candidates: dict[UnitName, int] = Field(
        min_length=1, description="Candidate name -> its press this step (for a button axis "
        "+1, -1 or 0). Each gives the signal `<name>.<candidate>`; `active` is taken.")
    horizon: int = Field(1, ge=1, le=MAX_HORIZON, description="Steps each plan looks ahead: "
                         "this step's press and `horizon - 1` follow-up presses.")
    follow: list[int] | None = Field(
        None, min_length=1, description="The presses a follow-up step may make (default: the "
        "candidates' presses, in their order).")

    @field_validator("candidates")
    @classmethod
    def _candidates_named(cls, candidates: dict[str, int]) -> dict[str, int]:
        if RESERVED_CANDIDATE in candidates:
            raise ValueError(f"a candidate may not be named {RESERVED_CANDIDATE!r} (the "
                             f"signal <name>.{RESERVED_CANDIDATE} is the look-ahead's own)")
        return candidates


class HierarchySpec(StrictModel):
    """A complete PCT agent: environment, perception, control units, actuator, run options."""

    name: str = Field(pattern=SPEC_NAME_PATTERN, description="Short name of this agent; it "
                      "names output files, so: letters, digits, `-`, `_` and `.`, not starting "
                      "with `.`.")
    description: str = Field("", description="What this hierarchy does.")
    env: EnvSpec
    perception: PerceptionPluginSpec
    units: dict[UnitName, UnitSpec] = Field(
        min_length=1, description="Control units by name, written top-down. A unit's level is "
        "1 + the highest level among the units its reference (and output function) reads; "
        "units that read no unit are level 1.")
    actuator: ActuatorSpec
    lookahead: dict[UnitName, LookaheadSpec] = Field(
        default_factory=dict, description="Look-aheads by name (see LookaheadSpec): each adds "
        "the signals `<name>.active` and `<name>.<candidate>` that units may read.")
    run: RunSpec = Field(default_factory=RunSpec)
    tune: dict[str, TuneRange] | None = Field(
        None, description="Parameters `pct tune` may change, by dotted path (e.g. "
        "`units.distance.gain`, `perception.params.aim_spread`, `actuator.dead_band`) -> range. "
        "Ignored by every other command.")
    reorganisation: ReorganisationSpec | None = Field(
        None, description="Online reorganisation by `pct reorganise` (see ReorganisationSpec). "
        "Ignored by every other command.")
