"""The numeric parameters `pct tune` searches: their paths in a spec, ranges and scales.

A parameter is named by its dotted path in the YAML (``units.distance.gain``,
``perception.params.aim_spread``, ``actuator.dead_band``, ``units.x.output.limit.1``).
Ranges come from the spec's ``tune:`` section (checked with file:line messages)
or from ``--param PATH=LOW:HIGH[:log]`` (checked with messages naming the option).
Search methods see every parameter in a normalised coordinate ``u`` in [0, 1],
linear in the value or in its logarithm where the range says ``log``.
"""

from __future__ import annotations

import copy
import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from typing import Any

from pct_core.errors import Path, SpecError, UsageError, allowed
from pct_core.spec.load import LoadedSpec
from pct_core.spec.model import TuneRange


@dataclass(frozen=True)
class TunableParam:
    """One searched parameter: where it is, its range, scale and value in the spec."""

    name: str
    """The dotted path as written, e.g. ``units.distance.gain``."""
    path: Path
    low: float
    high: float
    log: bool
    integer: bool
    """The field holds a whole number (e.g. ``max_bounces``): values are rounded."""
    start: float
    """The value in the spec being tuned (inside the range: trial 0 plays it)."""

    def to_unit(self, value: float) -> float:
        """The normalised coordinate of ``value`` (0 at low, 1 at high), clipped to [0, 1]."""
        if self.log:
            u = (math.log(value) - math.log(self.low)) / (math.log(self.high) - math.log(self.low)) \
                if value > 0 else 0.0
        else:
            u = (value - self.low) / (self.high - self.low)
        return min(1.0, max(0.0, u))

    def from_unit(self, u: float) -> float:
        """The value at normalised coordinate ``u`` (rounded for whole-number fields)."""
        u = min(1.0, max(0.0, float(u)))
        if self.log:
            value = math.exp(math.log(self.low) + u * (math.log(self.high) - math.log(self.low)))
        else:
            value = self.low + u * (self.high - self.low)
        value = min(self.high, max(self.low, value))
        return float(round(value)) if self.integer else value


def parse_path(text: str) -> Path:
    """``units.x.output.limit.1`` or ``units.x.output.limit[1]`` -> a key path."""
    parts: list[str | int] = []
    for piece in text.replace("[", ".").replace("]", "").split("."):
        if piece == "":
            raise ValueError(f"invalid parameter path {text!r} (expected dotted keys, e.g. "
                             "units.distance.gain)")
        parts.append(int(piece) if piece.isdigit() else piece)
    return tuple(parts)


def value_at(data: Any, path: Path) -> Any:
    """The value at ``path`` in ``data``; ValueError saying which key is unknown."""
    here = data
    for depth, key in enumerate(path):
        where = ".".join(str(p) for p in path[:depth]) or "the top level"
        if isinstance(here, Mapping):
            if key not in here:
                raise ValueError(f"unknown parameter path: no key {key!r} in {where}"
                                 + allowed(k for k in here if k != "tune"))
            here = here[key]
        elif isinstance(here, list):
            if not isinstance(key, int) or not 0 <= key < len(here):
                raise ValueError(f"unknown parameter path: {where} is a list of {len(here)}, "
                                 f"not indexable by {key!r}")
            here = here[key]
        else:
            raise ValueError(f"unknown parameter path: {where} is a value ({here!r}), not a "
                             "mapping")
    return here


def _param(name: str, rng: TuneRange, spec_data: dict[str, Any]) -> TunableParam:
    path = parse_path(name)
    if path and path[0] == "tune":
        raise ValueError("the tune section itself cannot be tuned")
    value = value_at(spec_data, path)
    if len(path) > 2 and path[0] == "units" and isinstance(spec_data.get("units"), Mapping) \
            and (spec_data["units"].get(path[1]) or {}).get("kind") == "switch":
        # a switch is written as `switch: {...}`: its gain, perception and output are what it
        # stands for, not keys a candidate spec may set (every trial would be refused)
        raise ValueError(f"units.{path[1]} is a switch: it has no {'.'.join(map(str, path[2:]))} "
                         "to tune (a switch routes a choice or compares; tune the units it feeds)")
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ValueError(f"not a numeric field (its value is {value!r})")
    integer = isinstance(value, int)
    if integer and math.floor(rng.high) < math.ceil(rng.low):
        raise ValueError(f"whole-number field: no whole number in [{rng.low:g}, {rng.high:g}]")
    if integer and rng.log and rng.low < 1:
        raise ValueError(f"whole-number field on a log scale needs low >= 1, got low {rng.low:g}")
    if not rng.low <= value <= rng.high:
        # trial 0 plays the spec's own values: a range without them would play another
        # candidate under that name (its edge)
        raise ValueError(f"the spec's value {value:g} is outside the range [{rng.low:g}, "
                         f"{rng.high:g}]; trial 0 plays the spec's own values: widen the range "
                         "or change the value")
    return TunableParam(name, path, rng.low, rng.high, rng.log, integer, float(value))


def spec_params(loaded: LoadedSpec) -> list[TunableParam]:
    """The parameters of ``loaded``'s ``tune:`` section; SpecError naming file:line."""
    section = loaded.spec.tune or {}
    data = loaded.spec.model_dump(mode="json")
    params, problems = [], []
    for name, rng in section.items():
        try:
            params.append(_param(name, rng, data))
        except ValueError as exc:
            problems.append(loaded.located.problem(("tune", name), str(exc)))
    if problems:
        raise SpecError(problems)
    return params


def parse_range_option(text: str) -> tuple[str, TuneRange]:
    """``PATH=LOW:HIGH[:log]`` -> (path, range); UsageError naming the option."""
    head = f"--param {text}"
    if "=" not in text:
        raise UsageError(f"{head}: expected PATH=LOW:HIGH or PATH=LOW:HIGH:log")
    name, _, rest = text.partition("=")
    pieces = rest.split(":")
    if len(pieces) not in (2, 3) or (len(pieces) == 3 and pieces[2] != "log"):
        raise UsageError(f"{head}: expected PATH=LOW:HIGH or PATH=LOW:HIGH:log")
    try:
        low, high = float(pieces[0]), float(pieces[1])
    except ValueError:
        raise UsageError(f"{head}: LOW and HIGH must be numbers") from None
    if not (math.isfinite(low) and math.isfinite(high)):
        raise UsageError(f"{head}: LOW and HIGH must be finite numbers")
    log = len(pieces) == 3
    if not low < high:
        raise UsageError(f"{head}: low must be < high, got low {low:g}, high {high:g}")
    if log and low <= 0:
        raise UsageError(f"{head}: log needs low > 0, got low {low:g}")
    return name.strip(), TuneRange(low=low, high=high, log=log)


def option_params(options: Iterable[str], loaded: LoadedSpec) -> list[TunableParam]:
    """The parameters given with ``--param``; UsageError naming the option."""
    data = loaded.spec.model_dump(mode="json")
    params = []
    for text in options:
        name, rng = parse_range_option(text)
        try:
            params.append(_param(name, rng, data))
        except ValueError as exc:
            raise UsageError(f"--param {text}: {exc}") from None
    return params


def tunable_params(loaded: LoadedSpec, options: Iterable[str] = ()) -> list[TunableParam]:
    """The spec's ``tune:`` parameters, with ``--param`` ones added or replacing them."""
    merged = {p.path: p for p in spec_params(loaded)}
    for param in option_params(options, loaded):
        merged[param.path] = param
    if not merged:
        raise UsageError(f"{loaded.file}: nothing to tune: add a tune: section to the spec or "
                         "give --param PATH=LOW:HIGH[:log]")
    return list(merged.values())


def substitute(data: Any, values: Mapping[Path, float]) -> Any:
    """A deep copy of ``data`` with the value at each path replaced."""
    result = copy.deepcopy(data)
    for path, value in values.items():
        here = result
        for key in path[:-1]:
            here = here[key]
        here[path[-1]] = value
    return result

