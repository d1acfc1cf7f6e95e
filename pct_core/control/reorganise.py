"""Online reorganisation: e-coli steps of units' parameters, driven by their own error.

Powers' reorganisation (Behavior: The Control of Perception, 1973, ch. 14) is PCT's
learning: a system whose intrinsic error stays high changes its own parameters at
random, keeping a change's direction while the error falls and tumbling to a new
direction when it rises, like the bacterium E. coli swimming up a gradient it cannot
sense directly. Here the intrinsic error of a reorganising *group* (one unit, one
level's units, or all of them together; see :class:`~pct_core.spec.model.ReorganisationSpec`) is a
leaky mean of its units' squared errors (with ``measure: absolute``, of their absolute
values), updated every control step::

    measure += leak * (sum of error**2 - measure)

(with a ``gate``, only on the steps it opens: e.g. those the ball reaches the paddle's row,
where the error is the miss itself; ``every`` then counts those steps; with the gate's
``outside`` weight w > 0 the closed steps count too, each as w of an open one:
``measure += leak * w * (sum - measure)``; ``error_of`` may give each unit's error a
factor in the sum, one at the open steps and one at the closed; ``over_limit`` adds, for
each unit it names, its drive beyond its output limit in half-widths times a factor: see
:func:`over_limit`), and every ``every``
steps each group takes one e-coli step in its own parameter space
(``log |gain|``, ``log`` of an output limit's half-width, a perception weight as it is):

- if its measure rose since its last step, it tumbles: a new direction, uniform on the
  unit sphere (with ``tumble: unless_falls``: if its measure did not fall, so a measure
  that stays exactly the same tumbles too);
- it moves ``rate * d / (d + error_scale)`` along its direction, ``d`` the error above the
  intrinsic ``reference`` (the error: the root of the measure, or the absolute measure
  itself), so the step grows with the error and a group at its reference rests; clipped
  into its bounds, a move that a bound stops entirely being a tumble too (with
  ``at_bounds: reflect``: reflected off a bound, that component of its direction turned
  back, so a walk does not slide along a bound).

Nothing but the units' errors (and with ``over_limit`` their drives) enters it: the
reorganiser never sees a score, a reward or a life count (it is given the hierarchy, not the
game). Every random draw comes from one generator seeded by ``(seed, episode)``, so an
episode's walk is repeatable from the parameters it starts with, which is what makes a run
resumable episode by episode. A value that did not move is left as it was (not recomputed
from its logarithm), so a walk that never moves plays exactly what the spec as written
plays.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Collection, Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from pct_core.control.hierarchy import Hierarchy
from pct_core.control.units import ControlUnit, Proportional
from pct_core.spec.model import ReorganisationSpec

LOG_KINDS = ("gain", "limit")
"""Parameter kinds that move on a log scale of their magnitude, their sign kept."""
LIMITED_FUNCTIONS = ("proportional", "limit", "integrator", "leaky_integrator")
"""Output functions whose ``limit`` a reorganisation may change (their ``low`` / ``high``)."""
OVER_LIMIT_FUNCTIONS = ("proportional", "limit")
"""Output functions whose output is their drive (gain x error) clipped to a limit, so the part
of the drive beyond it is what the unit asks for and cannot give (``over_limit``)."""


def over_limit(unit: ControlUnit, limit: float | None = None) -> float:
    """How far ``unit``'s drive (gain x error) of its last step is beyond a limit, in
    half-widths of the limit (0 inside it): beyond +-``limit``, or without it beyond the unit's
    output limit as it is now (a reorganised limit included)."""
    if limit is None:
        low, high = unit.function.low, unit.function.high  # type: ignore[attr-defined]
    else:
        low, high = -limit, limit
    drive = unit.gain * unit.error
    beyond = drive - high if drive > high else low - drive if drive < low else 0.0
    return 2.0 * beyond / (high - low)


def _limited(hierarchy: Hierarchy, name: str, limit: float | None) -> ControlUnit:
    """Unit ``name``, if a ``limit`` is given or its output is its drive clipped to a finite
    ``[low, high]`` (``proportional`` or ``limit``, as the spec checks ask); else ValueError
    (an unknown unit too)."""
    unit = hierarchy.units.get(name)
    if unit is None:
        raise ValueError(f"over_limit: unknown unit {name!r} (allowed: "
                         f"{', '.join(hierarchy.units)})")
    if limit is not None:
        return unit
    function = unit.function
    if not (isinstance(function, Proportional)  # Limit is one too
            and math.isfinite(function.low) and math.isfinite(function.high)
            and function.low < function.high):
        raise ValueError(f"over_limit: unit {unit.name!r} has no output limit its drive could "
                         f"pass (a limit of one of: {', '.join(OVER_LIMIT_FUNCTIONS)}, or give "
                         "the term a `limit`)")
    return unit


@dataclass(frozen=True)
class Knob:
    """One parameter that reorganises: a unit's gain, its output limit, or one input weight."""

    unit: str
    kind: str
    """``gain``, ``limit`` (the half-width of the output limit) or ``weight``."""
    key: str | None
    """The signal whose weight this is (``weight`` only)."""
    low: float
    high: float
    """Bounds of the value (of its magnitude for ``gain`` and ``limit``)."""

    @property
    def name(self) -> str:
        """``distance.gain``, ``distance.limit``, ``distance.weight.paddle_x``: CSV columns."""
        return f"{self.unit}.{self.kind}" + (f".{self.key}" if self.key is not None else "")

    @property
    def log(self) -> bool:
        return self.kind in LOG_KINDS

    def coordinate(self, value: float) -> float:
        """Where ``value`` is in the walk's space: ``log |value|``, or the value itself."""
        return math.log(abs(value)) if self.log else value

    def bounds(self) -> tuple[float, float]:
        """The bounds in the walk's space."""
        return (math.log(self.low), math.log(self.high)) if self.log else (self.low, self.high)

    def value(self, coordinate: float, sign: float) -> float:
        """The value at ``coordinate`` (with the sign the parameter started with)."""
        if not self.log:
            return min(max(coordinate, self.low), self.high)
        return sign * min(max(math.exp(coordinate), self.low), self.high)


def knobs_of(spec: ReorganisationSpec, hierarchy: Hierarchy, unit: str, *,
             strict: bool) -> list[Knob]:
    """The parameters of ``unit`` that ``spec`` lets reorganise.

    ``strict`` (a unit named in ``units``): a parameter the unit cannot have (a gain of 0,
    no output limit, no perceived signals) is a ValueError; otherwise (a unit of a
    reorganising level) it is left out.
    """
    parameters, knobs = spec.parameters, []
    control = hierarchy.units[unit]
    if parameters.gain is not None:
        if control.gain != 0.0:
            knobs.append(Knob(unit, "gain", None, parameters.gain.low, parameters.gain.high))
        elif strict:
            raise ValueError(f"unit {unit!r} has gain 0, which cannot reorganise (it keeps its "
                             "sign and moves by factors)")
    if parameters.limit is not None:
        try:
            hierarchy.parameter(unit, "limit")
            knobs.append(Knob(unit, "limit", None, parameters.limit.low, parameters.limit.high))
        except TypeError:
            if strict:
                raise ValueError(f"unit {unit!r} has no output limit to reorganise") from None
    if parameters.weights is not None:
        signals = hierarchy.input_of(unit).signals
        if not signals and strict:
            raise ValueError(f"unit {unit!r} perceives no signals whose weights could "
                             "reorganise")
        knobs += [Knob(unit, "weight", name, parameters.weights.low, parameters.weights.high)
                  for name in signals]
    return knobs


def groups_of(spec: ReorganisationSpec, hierarchy: Hierarchy) -> dict[str, tuple[str, ...]]:
    """Group name -> its units: each unit of ``units`` alone, or each level of ``levels``, or
    (``together``) all of them as one group, ``all``."""
    if spec.together:
        levels = set(spec.levels or ())
        return {"all": tuple(spec.units) if spec.units is not None else
                tuple(n for n in hierarchy.order if hierarchy.levels[n] in levels)}
    if spec.units is not None:
        return {name: (name,) for name in spec.units}
    return {f"level{level}": tuple(n for n in hierarchy.order if hierarchy.levels[n] == level)
            for level in spec.levels or ()}


def random_heading(rng: np.random.Generator, size: int) -> np.ndarray:
    """A direction uniform on the unit sphere of ``size`` dimensions, drawn from ``rng``."""
    while True:
        vector = rng.standard_normal(size)
        norm = float(np.linalg.norm(vector))
        if norm > 1e-12:
            return vector / norm


def bounded_move(spec: ReorganisationSpec, x: np.ndarray, heading: np.ndarray, size: float,
                 low: np.ndarray, high: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``x`` moved ``size`` along ``heading`` and kept in ``[low, high]``, and the heading
    on from there. ``at_bounds: clip``: the move clipped, the heading kept. ``reflect``: a
    coordinate that would pass a bound comes back inside by as much as it overshot, and that
    component of the heading turns back, so the walk bounces off the bound rather than
    resting on it (a step longer than the whole range ends at the far bound)."""
    target = x + size * heading
    if spec.at_bounds == "clip":
        return np.clip(target, low, high), heading
    below, above = target < low, target > high
    reflected = np.where(below, 2.0 * low - target, np.where(above, 2.0 * high - target, target))
    return np.clip(reflected, low, high), np.where(below | above, -heading, heading)


def no_progress(spec: ReorganisationSpec, measure: float, last: float) -> bool:
    """Whether a walk whose measure went from ``last`` to ``measure`` tumbles: it rose
    (``tumble: rises``), or it did not fall (``tumble: unless_falls``)."""
    return measure >= last if spec.tumble == "unless_falls" else measure > last


def step_length(spec: ReorganisationSpec, rate: float, measure: float) -> float:
    """How far an e-coli step moves: ``rate * d / (d + error_scale)``, ``d`` the error above
    the intrinsic ``reference`` (the error: the absolute ``measure``, or the root of the
    squared one)."""
    error = measure if spec.measure == "absolute" else math.sqrt(measure)
    above = max(error - spec.reference, 0.0)  # what the intrinsic reference leaves
    return rate * above / (above + spec.error_scale)


def gate_of(spec: ReorganisationSpec, hierarchy: Hierarchy) -> Callable[[], bool] | None:
    """Whether this step's gate is open: the section's ``gate`` compiled against the
    hierarchy (its input read from this step's signals and units), or None (no gate: every
    step is open)."""
    gate = spec.gate
    if gate is None:
        return None
    read, opens = hierarchy.reader(gate.source()), gate.opens
    return lambda: opens(read())


class _Walk:
    """One group's e-coli walk: the units whose errors it measures (its own, or the section's
    ``error_of``), its parameters, position, heading and measure."""

    def __init__(self, name: str, units: Sequence[tuple[ControlUnit, float, float]],
                 knobs: Sequence[Knob], values: Sequence[float]) -> None:
        """``units``: each measured unit with the factors of its error at an open step and at
        a closed one (``error_of``'s, or 1 and 1)."""
        self.name, self.knobs = name, tuple(knobs)
        self.units = tuple(unit for unit, _, _ in units)
        self.open_factors = tuple(f for _, f, _ in units)
        self.closed_factors = tuple(f for _, _, f in units)
        self.values = [float(v) for v in values]
        self.signs = [math.copysign(1.0, v) for v in self.values]
        self.x = np.array([k.coordinate(v) for k, v in zip(knobs, self.values)])
        bounds = [k.bounds() for k in knobs]
        self.low = np.array([b[0] for b in bounds])
        self.high = np.array([b[1] for b in bounds])
        self.direction = np.zeros(len(knobs))
        self.total = 0.0
        """The weighted sum over this episode's measured steps of the group's squared (or
        absolute) error (the weights: 1, or the gate's ``outside`` on a closed step)."""
        self.measure: float | None = None
        self.last: float | None = None
        self.tumbles = 0


class Reorganiser:
    """Reorganises a hierarchy's parameters from its units' errors while it plays.

    Call :meth:`start_episode` after the hierarchy's reset, :meth:`observe` after every
    control step (it reads the units' ``error`` of that step); it changes the
    hierarchy's parameters (:meth:`Hierarchy.retune`) every ``spec.every`` steps.
    """

    def __init__(self, spec: ReorganisationSpec, hierarchy: Hierarchy, *,
                 seed: int | None = None, fixed: Collection[str] = ()) -> None:
        """``fixed``: units that never reorganise (the spec's switches: a switch's gain is
        its comparison's sign, not a parameter), left out of a level's walk."""
        self.spec, self.hierarchy = spec, hierarchy
        self.seed = spec.seed if seed is None else seed
        self._walks: list[_Walk] = []
        weights = spec.error_weights()
        for name, units in groups_of(spec, hierarchy).items():
            units = tuple(u for u in units if u not in fixed)
            knobs = [k for unit in units
                     for k in knobs_of(spec, hierarchy, unit, strict=spec.units is not None)]
            if not knobs:
                continue
            values = [hierarchy.parameter(k.unit, k.kind, k.key) for k in knobs]
            measured = weights if weights is not None else {u: (1.0, 1.0) for u in units}
            for knob, value in zip(knobs, values):
                magnitude = abs(value) if knob.log else value
                if not knob.low <= magnitude <= knob.high:
                    raise ValueError(f"{knob.name} is {value:g}, outside its bounds "
                                     f"[{knob.low:g}, {knob.high:g}]")
            self._walks.append(_Walk(name, [(hierarchy.units[u], o, c)
                                            for u, (o, c) in measured.items()], knobs, values))
        if not self._walks:
            raise ValueError("no unit has a parameter that may reorganise")
        self._absolute = spec.measure == "absolute"
        self._over = tuple((_limited(hierarchy, name, term.limit), term.limit, term.open,
                            term.closed) for name, term in (spec.over_limit or {}).items())
        """``over_limit``'s units and factors: their drive beyond the limit, in every measure."""
        self._gate = gate_of(spec, hierarchy)
        self._outside = spec.gate.outside if spec.gate is not None else 0.0
        self._during_play = spec.walk == "play"
        """False under ``walk: episodes``: the measures run, the values stay (the steps are
        :mod:`pct_core.reorganisation.between`'s)."""
        self._rng = np.random.default_rng([self.seed, 0])
        self._rate = spec.rate
        self._count = 0
        self._measured = 0
        self._weight = 0.0
        self._error_sum = 0.0
        self.reorganisations = 0

    def groups(self) -> dict[str, list[Knob]]:
        """Each walk's name (a CSV ``error.<group>`` column) -> its parameters."""
        return {walk.name: list(walk.knobs) for walk in self._walks}

    @property
    def knobs(self) -> list[Knob]:
        """Every reorganising parameter, group by group."""
        return [k for walk in self._walks for k in walk.knobs]

    def values(self) -> dict[str, float]:
        """Every reorganising parameter's value now, by :attr:`Knob.name`."""
        return {k.name: v for walk in self._walks for k, v in zip(walk.knobs, walk.values)}

    def set_values(self, values: Mapping[str, float]) -> None:
        """Put parameters (by :attr:`Knob.name`, e.g. from an earlier episode) into the walk
        and the hierarchy; names not given keep their values. Out of bounds: ValueError."""
        changes = {}
        for walk in self._walks:
            for i, knob in enumerate(walk.knobs):
                if knob.name not in values:
                    continue
                value = float(values[knob.name])
                magnitude = abs(value) if knob.log else value
                flipped = knob.log and math.copysign(1.0, value) != walk.signs[i]
                if flipped or not knob.low <= magnitude <= knob.high:
                    raise ValueError(f"{knob.name} {value:g} is outside its bounds "
                                     f"[{knob.low:g}, {knob.high:g}] or has changed sign")
                walk.values[i] = value
                walk.x[i] = knob.coordinate(value)
                changes[(knob.unit, knob.kind, knob.key)] = value
        if changes:
            self.hierarchy.retune(changes)

    def start_episode(self, episode: int, rate_factor: float = 1.0) -> None:
        """Begin episode number ``episode``: the measures start again, every group draws a new
        heading from the generator of ``(seed, episode)``; the parameters carry on.
        ``rate_factor`` (in (0, 1]) multiplies the section's ``rate`` for this episode: what
        ``settle`` asks for (:mod:`pct_core.reorganisation.settle`)."""
        if not 0.0 < rate_factor <= 1.0:
            raise ValueError(f"rate_factor must be in (0, 1], got {rate_factor:g}")
        self._rate = self.spec.rate * rate_factor
        self._rng = np.random.default_rng([self.seed, episode])
        self._count = 0
        self._measured = 0
        self._weight = 0.0
        self._error_sum = 0.0
        self.reorganisations = 0
        for walk in self._walks:
            walk.measure = walk.last = None
            walk.tumbles, walk.total = 0, 0.0
            walk.direction = self._heading(len(walk.knobs))

    @property
    def rate(self) -> float:
        """The largest step of this episode: the section's ``rate`` times its rate factor."""
        return self._rate

    @property
    def steps(self) -> int:
        """Control steps observed since :meth:`start_episode`."""
        return self._count

    @property
    def measured_steps(self) -> int:
        """Steps the gate opened since :meth:`start_episode` (every step without a gate): the
        steps ``every`` counts (with the gate's ``outside`` weight the closed steps update the
        measures too, at that weight)."""
        return self._measured

    @property
    def tumbles(self) -> int:
        """Tumbles of every group since :meth:`start_episode`."""
        return sum(walk.tumbles for walk in self._walks)

    @property
    def mean_error(self) -> float:
        """The episode's intrinsic error so far: the mean over its measured steps (every step,
        or those the gate opened; with the gate's ``outside`` weight, every step weighted) of
        the sum of every measured unit's squared (or absolute) error, each times its
        ``error_of`` factor, and of ``over_limit``'s terms (0 before the first)."""
        return self._error_sum / self._weight if self._weight else 0.0

    def group_errors(self) -> dict[str, float]:
        """Each group's share of :attr:`mean_error`: its mean squared (or absolute) error this
        episode (over its measured steps)."""
        weight = self._weight if self._weight else 1.0
        return {walk.name: walk.total / weight for walk in self._walks}

    def measures(self) -> dict[str, float | None]:
        """Each group's running measure now (what its next e-coli step compares; None before
        its first measured step)."""
        return {walk.name: walk.measure for walk in self._walks}

    def observe(self) -> None:
        """One control step has run: update the measures (if the gate, when there is one, is
        open; a closed one at its ``outside`` weight, not at all at 0); every ``every`` open
        steps, reorganise."""
        self._count += 1
        gate = self._gate
        is_open = gate is None or gate()
        weight = 1.0 if is_open else self._outside
        if weight == 0.0:
            return
        leak, total, absolute = self.spec.leak * weight, 0.0, self._absolute
        over = 0.0
        for unit, limit, at_open, at_closed in self._over:
            factor = at_open if is_open else at_closed
            if factor == 0.0:
                continue
            beyond = over_limit(unit, limit)
            over += factor * (beyond if absolute else beyond * beyond)
        for walk in self._walks:
            term = over
            factors = walk.open_factors if is_open else walk.closed_factors
            for unit, factor in zip(walk.units, factors):
                error = unit.error
                term += factor * (abs(error) if absolute else error * error)
            total += term
            walk.total += weight * term
            measure = walk.measure
            walk.measure = term if measure is None else measure + leak * (term - measure)
        self._error_sum += weight * total
        self._weight += weight
        if not is_open:
            return
        self._measured += 1
        if self._during_play and self._measured % self.spec.every == 0:
            self._reorganise()

    def _heading(self, size: int) -> np.ndarray:
        return random_heading(self._rng, size)

    def _reorganise(self) -> None:
        """One e-coli step of every group (see the module docstring)."""
        spec, changes = self.spec, {}
        self.reorganisations += 1
        for walk in self._walks:
            measure = walk.measure if walk.measure is not None else 0.0
            if walk.last is not None and no_progress(spec, measure, walk.last):
                walk.direction = self._heading(len(walk.knobs))
                walk.tumbles += 1
            walk.last = measure
            size = step_length(spec, self._rate, measure)
            moved, walk.direction = bounded_move(spec, walk.x, walk.direction, size, walk.low,
                                                 walk.high)
            if size > 0.0 and np.array_equal(moved, walk.x):  # a bound stops it: tumble
                walk.direction = self._heading(len(walk.knobs))
                walk.tumbles += 1
            for i, knob in enumerate(walk.knobs):
                if moved[i] != walk.x[i]:
                    walk.x[i] = moved[i]
                    walk.values[i] = knob.value(float(moved[i]), walk.signs[i])
                changes[(knob.unit, knob.kind, knob.key)] = walk.values[i]
        self.hierarchy.retune(changes)
