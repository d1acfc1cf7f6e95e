"""Switches: units that only route a choice or compare, written as such in the YAML.

A unit whose perception is a constant 0 and whose output function picks among options
(``choose``, ``selector``) is a switch, not a control unit: it has no perception to control, no
reference and no gain. So is a threshold: a unit whose output is the sign of reference minus
perception. Written with ``switch:``, the YAML says so::

    shot:
      switch: {function: choose, scores: [...], minimum: 1.0}
    hook:
      switch: {compare: {signals: {ball_x: 1.0, ball_vx: 100.0}}, below: 118}

The loader turns a switch into the unit it stands for (:func:`unit_data`), marked ``kind:
switch``: a ``function`` switch is that output function on perception 0; a ``compare`` switch is
output ``sign`` with reference the threshold and gain +1 (``below``: +1 while the input is below
it, -1 above it) or -1 (``above``), 0 exactly at it. So both forms play exactly alike, and the
spec hash, which leaves ``kind`` out, is the same for both. Problems found later in the unit
are reported at the ``switch`` keys the file holds (:func:`file_path`).
"""

from __future__ import annotations

import math
from typing import Any

SWITCH_FUNCTIONS = ("choose", "selector")
"""Output functions that ignore the error: what a ``function`` switch may be."""
COMPARISONS = ("above", "below")
CONTROL_KEYS = ("perception", "reference", "gain", "output")
"""What a control unit has and a switch has not."""
SWITCH = "switch"


def unit_data(raw: dict[str, Any]) -> dict[str, Any]:
    """The unit a raw ``{switch: ...}`` unit stands for; ValueError (one line) if it is not one."""
    switch = raw[SWITCH]
    if not isinstance(switch, dict):
        raise ValueError("switch must be a mapping: {function: choose|selector, ...} or "
                         "{compare: INPUT, above|below: NUMBER}")
    given = [k for k in CONTROL_KEYS if k in raw]
    if given:
        raise ValueError(f"a switch has no {', '.join(CONTROL_KEYS)} (it routes a choice or "
                         f"compares, it controls nothing): remove {', '.join(given)}, or write "
                         "the unit without switch")
    rest = {k: v for k, v in raw.items() if k != SWITCH}
    if "function" in switch:
        if switch["function"] not in SWITCH_FUNCTIONS:
            raise ValueError(f"switch function is {switch['function']!r}, not one that ignores "
                             f"the error (allowed: {', '.join(SWITCH_FUNCTIONS)}); a function of "
                             "the error belongs to a control unit's output")
        misplaced = [k for k in ("compare", *COMPARISONS) if k in switch]
        if misplaced:
            raise ValueError(f"a switch is a function or a comparison, not both: remove "
                             f"{', '.join(misplaced)} or function")
        return {**rest, "kind": SWITCH, "perception": 0, "output": dict(switch)}
    extra = sorted(set(switch) - {"compare", *COMPARISONS})
    if extra:
        raise ValueError(f"unknown switch key {extra[0]!r} (allowed: function and its "
                         "parameters, or compare and one of above, below)")
    sides = [k for k in COMPARISONS if k in switch]
    if "compare" not in switch or len(sides) != 1:
        raise ValueError("a comparison switch needs compare (its input, as a perception is "
                         "written) and exactly one of above, below (the threshold)")
    threshold = switch[sides[0]]
    if isinstance(threshold, bool) or not isinstance(threshold, (int, float)) \
            or not math.isfinite(threshold):
        raise ValueError(f"switch {sides[0]} is {threshold!r}, not a finite number")
    return {**rest, "kind": SWITCH, "perception": switch["compare"], "reference": threshold,
            "gain": 1.0 if sides[0] == "below" else -1.0, "output": "sign"}


def file_path(unit: dict[str, Any], rest: tuple[str | int, ...]) -> tuple[str | int, ...]:
    """Where, in a switch as the file writes it, a problem at ``rest`` of the unit it stands
    for is: ``output.scores`` of a function switch is ``switch.scores``, ``perception`` of a
    comparison is ``switch.compare``, its ``reference`` is ``switch.above``."""
    switch = unit.get(SWITCH)
    if not isinstance(switch, dict) or not rest or rest[0] not in CONTROL_KEYS:
        return rest
    key, tail = rest[0], rest[1:]
    if "function" in switch:
        return (SWITCH, *tail) if key == "output" else (SWITCH,)
    if key == "perception":
        return (SWITCH, "compare", *tail)
    if key == "reference":
        side = next((k for k in COMPARISONS if k in switch), COMPARISONS[0])
        return (SWITCH, side)
    return (SWITCH,)
