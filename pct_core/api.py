"""The pctagent plugin API: everything a perception plugin imports, in one documented module.

A plugin is any importable module registered under the ``pctagent`` entry-point
group of its distribution::

    [project.entry-points.pctagent]
    mygame = "my_package.plugin"

The module implements the hook :func:`pct_register_perceptions`, marked with
:data:`hookimpl`, and registers one :class:`PerceptionProvider` per perception
it offers. A provider's ``factory`` builds a :class:`Perceiver`, which turns
each raw frame into signal values (it runs once per emulator step: keep
``perceive`` cheap and return a plain ``dict``; or hand the values back by
position, below). The built-in Breakout, Pong
and paper plugins are registered the same way, through the ``pctagent``
distribution's own entry points, and import only from this module.

Hook names are checked when a plugin is registered (pluggy's
``check_pending``): a misspelled hook is reported as an error of that plugin
instead of being silently ignored.

**Signals by position** (optional, added after 0.1). ``perceive`` returns a
dict, and every perceiver written against 0.1 keeps working as it is. A
perceiver that runs every emulator step and wants to skip building that dict
may also offer the two members of :class:`PositionalPerceiver`: a
``signal_order`` attribute (its declared signals, each exactly once, in a fixed
order) and a ``perceive_values(frame)`` method that returns this frame's values
in that order (a ``list`` of floats is the fastest; any sequence works). The
agent then calls ``perceive_values`` instead of ``perceive`` each step, the
hierarchy reads the values by position (its readers are compiled against that
order once, when it is built), and the signals are checked as a dict's are: a
value that is NaN, infinite or not a number, or one value too few, stops the
episode with one line naming the signal. ``Agent.signals`` is still the dict
of every signal (the perceiver's, then the core's), built only when something
asks for it (``pct trace``, ``pct record``). ``reset(frame)`` and ``perceive``
stay as they are (``perceive`` must still return the dict: tools and tests call
it); both methods must give the same values. The built-in ``objects`` perception
does this with ``detector: numba``. Example::

    class MyPerceiver:
        signal_order = ("ball_x", "ball_y", "ball_present")

        def perceive_values(self, frame):
            x, y, seen = self._find(frame)
            return [x, y, seen]

        def perceive(self, frame):
            return dict(zip(self.signal_order, self.perceive_values(frame)))

**Own actions** (optional, added after 0.1). A perceiver may also offer
``note_action(action: int) -> None`` (:class:`ActionNotingPerceiver`). The agent
calls it with every action it takes, right after choosing it and before the
emulator plays it (an index into the environment's action set:
``EnvInfo.action_meanings[action]`` is its meaning); the next ``perceive`` sees
the frame that action led to. It is an efference copy, for a perceiver that
models the consequences of the agent's own presses (Breakout's perceiver
keeps the presses made and reports them in its ``paddle_ball`` state, for the
``paddle_response`` forward model); the perceiver still chooses nothing. A
perceiver without it is stepped exactly as before. It is not called for the
no-op starts of a protocol (they are played before ``reset``). Example::

    def note_action(self, action):
        self.last_press = self.press_of_meaning[action]

**Look-ahead** (optional, added after 0.3). A plugin may also register forward
models (hook :func:`pct_register_forward_models`, :class:`ForwardModelEntry`). A
model reads a *state* that a perceiver reports: the provider lists the kinds in
``states`` and its perceivers offer ``model_state(kind)``
(:class:`StateReportingPerceiver`), what is, never a choice. A spec's
``lookahead:`` section names the model, candidate presses and a horizon; every step
the core scores each candidate by the best plan that begins with its press
(:class:`Lookahead`, :func:`best_scores`) and adds the signals
``<name>.<candidate>`` and ``<name>.active`` for a ``choose`` switch to pick from.
See docs/plugins.md, "Look-ahead".

**Overlays.** A perceiver may also offer the optional method ``annotations()
-> list[Annotation]`` describing what its last ``perceive`` call found, as
shapes in frame pixels (:class:`BoxMark`, :class:`PointMark`, :class:`LineMark`;
``Box``, ``Point`` and ``Line`` are their 0.1 names, kept as aliases). Only
``pct record`` calls it, to draw overlays on the video; it is never on the hot
path. Without it the overlays are drawn from well-known signals
(``ball_x``/``ball_y``, ``paddle_x``/``paddle_y``, ``landing_x``,
``crossing_y``). Coordinates: ``x`` grows to the right from column 0, ``y``
downwards from row 0. A :class:`BoxMark` is the pixel rectangle ``x .. x+w-1`` by
``y .. y+h-1`` (what ``cv2.boundingRect`` returns); :class:`PointMark` and
:class:`LineMark` take pixel-centre coordinates. ``label`` is drawn next to the
shape (usual ones: ``ball``, ``paddle``, ``opponent``, ``landing``,
``crossing``); ``colour`` is ``(r, g, b)`` or ``None`` for the label's default
(:data:`LABEL_COLOURS`). Example, in a Breakout perceiver::

    from pct_core.api import BoxMark, PointMark

    def annotations(self):
        shapes = [BoxMark(self.paddle_left, 189, self.paddle_width, 4, "paddle")]
        shapes.append(PointMark(self.landing_x, 187.5, "landing"))
        return shapes
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any, Literal, Protocol, runtime_checkable

import numpy as np
import pluggy
from pydantic import BaseModel

from pct_core.control.lookahead import (  # noqa: F401  (re-exported for plugins)
    ForwardModel,
    Lookahead,
    Plan,
    best_scores,
    follow_ups,
)

PROJECT_NAME = "pctagent"
"""The entry-point group and pluggy project name."""

hookspec = pluggy.HookspecMarker(PROJECT_NAME)
hookimpl = pluggy.HookimplMarker(PROJECT_NAME)
"""Mark a plugin's hook implementations with ``@hookimpl``."""


@dataclass(frozen=True)
class EnvInfo:
    """Facts about the environment a perceiver is built for."""

    env_id: str
    obs_shape: tuple[int, ...]
    """Shape of the observation: ``(210, 160, 3)`` for RGB, ``(210, 160)`` for grayscale."""
    obs_type: str
    """``"rgb"`` or ``"grayscale"``."""
    frameskip: int
    """Emulator frames per environment step (1 for ``*NoFrameskip-v4``, 4 for ``ALE/*-v5``)."""
    action_meanings: tuple[str, ...]
    repeat_action_probability: float = 0.0
    """Sticky actions: the chance that a frame repeats the previous frame's input (0.25 for
    ``ALE/*-v5``, 0 for ``*NoFrameskip-v4``). Added after 0.1 (0 where it is not known)."""


@runtime_checkable
class Perceiver(Protocol):
    """Turns frames into signals. One instance plays one episode at a time.

    Optional (not part of this protocol, see the module doc,
    :class:`AnnotatingPerceiver` and :class:`PositionalPerceiver`)::

        def annotations(self) -> list[Annotation]:
            # what the last perceive() call found, as shapes in frame pixels

        signal_order: Sequence[str]
        def perceive_values(self, frame) -> Sequence[float]:
            # the signals by position: the agent steps the perceiver through this

        def note_action(self, action: int) -> None:
            # the action the agent takes on the frame just perceived (ActionNotingPerceiver)
    """

    def reset(self, frame: np.ndarray) -> None:
        """Forget all state; ``frame`` is the first observation of a new episode."""

    def perceive(self, frame: np.ndarray) -> dict[str, float]:
        """Return the value of every declared signal for this frame.

        Missing objects are reported through the provider's own signals (e.g. a
        ``ball_present`` signal of 0.0) and the last known values, never NaN.
        """


@runtime_checkable
class PositionalPerceiver(Protocol):
    """A perceiver that also hands back its signal values by position (optional; see the
    module doc, "Signals by position"). The agent steps it through :meth:`perceive_values`."""

    signal_order: Sequence[str]
    """The provider's declared signals for this perceiver's parameters, each exactly once, in
    the order :meth:`perceive_values` returns their values (fixed for the perceiver's life)."""

    def perceive_values(self, frame: np.ndarray) -> Sequence[float]:
        """This frame's value of every signal, ``values[i]`` for ``signal_order[i]``: the values
        ``perceive(frame)`` would return. The agent copies them out at once, so this may be
        the same list each call, rewritten."""
        ...


@runtime_checkable
class ActionNotingPerceiver(Protocol):
    """A perceiver told of every action the agent takes (optional; see the module doc, "Own
    actions")."""

    def note_action(self, action: int) -> None:
        """``action`` (an index into the environment's action set) is about to be played; the
        next frame given to ``perceive`` is the one it leads to."""
        ...


@dataclass(frozen=True)
class PerceptionProvider:
    """One perception a plugin contributes, selected in YAML by ``name``."""

    name: str
    """The value of ``perception.plugin`` in a hierarchy YAML."""
    signals: Mapping[str, str]
    """Signal name -> one-line description (with units), in a stable order."""
    factory: Callable[[Any, EnvInfo], Perceiver]
    """Build a perceiver from validated parameters (an instance of ``params_model``)."""
    params_model: type[BaseModel] | None = None
    """Pydantic model of ``perception.params``; ``None`` accepts no parameters."""
    description: str = ""
    launch_action: str | None = None
    """Per-game helper: the action meaning that launches/serves a ball (e.g. ``"FIRE"``)."""
    launch_signal: str | None = None
    """Per-game helper: a signal that is > 0.5 while a launch is needed."""
    extra: Mapping[str, Any] = field(default_factory=dict)
    requires_obs_type: Literal["rgb", "grayscale"] | None = None
    """The observation the perceiver needs (``"rgb"`` or ``"grayscale"``; ``None``: either).

    ``pct validate`` (and every command that loads a spec) refuses a spec whose
    environment gives other frames, with one line naming this provider, before
    the game starts. Signal names ``press_rate`` and ``press_rate_*`` are
    reserved for the core (the actuator's press rates) and refused likewise.
    """
    games: tuple[str, ...] = ()
    """The games this perception is written for, as ALE game names (``"breakout"``,
    ``"space_invaders"``; case, ``_`` and ``-`` do not matter) or exact env ids;
    ``pct validate`` refuses a spec that uses it on another game. Empty (the 0.1
    default): any game."""
    signals_for: Callable[[Any], Mapping[str, str]] | None = None
    """Optional: the signals for given validated parameters, when they depend on them.

    A provider configured by its parameters (the built-in ``objects``
    perception names its signals after the objects its YAML declares) sets
    this; ``pct validate`` then checks signal names against
    ``signals_for(params)`` and ``signals`` only documents them (patterns such
    as ``<object>_x``). ``None``: the signals are ``signals``, whatever the
    parameters.
    """

    retired_signals: Mapping[str, str] = field(default_factory=dict)
    """Signals an earlier version provided and this one does not, each with what replaced it.

    A spec written for that version then fails with one line saying the signal
    was retired and where its meaning went, instead of "unknown signal".
    """

    states: Mapping[str, str] = field(default_factory=dict)
    """States its perceivers report for forward models (added after 0.3): kind -> one-line
    description. A perceiver of a provider with states offers ``model_state(kind)``
    (:class:`StateReportingPerceiver`); a spec's ``lookahead:`` may use a forward model
    that reads one of these kinds. Empty: none."""

    def signals_of(self, params: Any) -> Mapping[str, str]:
        """The signals a perceiver built from ``params`` returns."""
        if self.signals_for is None:
            return self.signals
        return self.signals_for(params)


@runtime_checkable
class StateReportingPerceiver(Protocol):
    """A perceiver that reports a state for forward models (optional; see "Look-ahead" in
    docs/plugins.md)."""

    def model_state(self, kind: str) -> Any:
        """The state of kind ``kind`` (one of its provider's ``states``) as of the frame just
        perceived: what is (positions, velocities, the presses made), never a choice. Called
        after every ``perceive``; it may return the same object each step, updated."""
        ...


@dataclass(frozen=True)
class ForwardModelEntry:
    """A forward model a plugin contributes (``pct_register_forward_models``), selected in a
    spec's ``lookahead:`` by ``name``.

    ``factory(params, env)`` builds a :class:`~pct_core.control.lookahead.ForwardModel`
    from validated parameters (an instance of ``params_model``, or None) for one
    environment. The model reads the state of kind ``state`` that the perceiver reports.
    """

    name: str
    summary: str
    """One line: what the model predicts and what its score means."""
    state: str
    """The kind of state it reads (a perception provider's ``states`` key)."""
    factory: Callable[[Any, EnvInfo], ForwardModel]
    params_model: type[BaseModel] | None = None
    """Pydantic model of the look-ahead's ``params``; ``None`` accepts no parameters."""


# --- overlay shapes (optional annotations() of a perceiver) -------------------

Colour = tuple[int, int, int]
"""An ``(r, g, b)`` colour, each 0..255."""

YELLOW: Colour = (255, 220, 0)
GREEN: Colour = (60, 230, 90)
MAGENTA: Colour = (255, 60, 255)
CYAN: Colour = (0, 220, 255)
ORANGE: Colour = (255, 150, 30)
RED: Colour = (255, 60, 60)
WHITE: Colour = (255, 255, 255)

LABEL_COLOURS: dict[str, Colour] = {
    "ball": YELLOW,
    "paddle": GREEN,
    "opponent": ORANGE,
    "landing": MAGENTA,
    "crossing": MAGENTA,
    "path": CYAN,
}
"""The colour of a shape whose ``colour`` is ``None``, by label (others are white)."""


@dataclass(frozen=True, slots=True)
class BoxMark:
    """A detected object: the pixel rectangle ``x .. x+w-1`` by ``y .. y+h-1``."""

    x: float
    y: float
    w: float
    h: float
    label: str = ""
    colour: Colour | None = None


@dataclass(frozen=True, slots=True)
class PointMark:
    """A point of interest, e.g. the predicted landing point, at pixel centre ``(x, y)``."""

    x: float
    y: float
    label: str = ""
    colour: Colour | None = None
    marker: Literal["cross", "circle", "diamond"] = "cross"


@dataclass(frozen=True, slots=True)
class LineMark:
    """A segment from ``(x0, y0)`` to ``(x1, y1)``, e.g. one leg of a predicted path."""

    x0: float
    y0: float
    x1: float
    y1: float
    label: str = ""
    colour: Colour | None = None
    dashed: bool = False


Annotation = BoxMark | PointMark | LineMark
"""Any shape a perceiver can describe."""

# The 0.1 names of the shapes, kept for plugins written against them (``Box``
# clashed with :class:`pct_perception.Box`, a detected object, not an overlay).
Box = BoxMark
Point = PointMark
Line = LineMark


@runtime_checkable
class AnnotatingPerceiver(Protocol):
    """A perceiver that also describes what it last perceived (the optional method)."""

    def annotations(self) -> list[Annotation]:
        """Shapes for the frame given to the last ``perceive`` call; ``[]`` if nothing is seen."""
        ...


def colour_of(shape: Annotation) -> Colour:
    """The shape's colour, or its label's default."""
    if shape.colour is not None:
        return shape.colour
    return LABEL_COLOURS.get(shape.label, WHITE)


def refuse_moved_params(value: Any, moved: tuple[str, ...], where: str) -> Any:
    """For a ``model_validator(mode="before")`` of a provider's parameter model.

    Parameters that a later version took out of the perceiver (because they were
    choices, now made by units of the hierarchy) fail with one line that says so
    and where they went, instead of pydantic's "extra inputs are not permitted".
    """
    if isinstance(value, dict):
        gone = [key for key in moved if key in value]
        if gone:
            raise ValueError(f"{gone[0]} is no longer a perception parameter: {where}")
    return value


# --- hooks ----------------------------------------------------------------

# What a plugin's pct_register_functions needs (the function registry's types).
from pct_core.control.functions import (  # noqa: E402
    FunctionContext,
    FunctionParams,
    OutputFunctionEntry,
)

@hookspec
def pct_register_perceptions(register: Callable[[PerceptionProvider], None]) -> None:
    """Contribute perception providers.

    Call ``register(provider)`` once for each :class:`PerceptionProvider` the
    plugin offers. A YAML hierarchy selects one by its ``name`` under
    ``perception.plugin``; the provider's signals are the names that units may
    perceive.
    """


@hookspec
def pct_register_functions(register: Callable[[Any], None]) -> None:
    """Contribute output functions (optional hook).

    Call ``register(entry)`` once for each
    :class:`pct_core.control.functions.OutputFunctionEntry` the plugin offers:
    a name, a one-line summary, a pydantic parameter model (a subclass of
    ``FunctionParams``) and a factory ``factory(params, context) -> function``.
    A YAML unit then selects it with ``output: {function: NAME, ...params}``.
    The name must not be one of the built-ins or another plugin's. See
    docs/graph.md, "Output functions from a plugin".
    """


@hookspec
def pct_register_forward_models(register: Callable[[ForwardModelEntry], None]) -> None:
    """Contribute forward models for look-ahead (optional hook, added after 0.3).

    Call ``register(entry)`` once for each :class:`ForwardModelEntry` the plugin
    offers. A spec's ``lookahead:`` section selects one by its ``name``; the core
    then scores the candidate presses with it every step. The name must not be
    another plugin's. See docs/plugins.md, "Look-ahead".
    """
