"""A spec's YAML text with some values replaced, its comments and layout kept.

The tuned copy of a spec should read like the original: the same comments, key
order and flow style, only the tuned numbers changed. Each value is replaced
in place at the character span of its YAML scalar. A value that is not written
in the file (a field left at its default) cannot be replaced in place; then the
whole spec is written out again from its data (comments lost), which is always
correct.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import yaml

from pct_core.errors import Path
from pct_core.tuning.params import substitute


def format_number(value: float, integer: bool = False, digits: int = 6) -> str:
    """A YAML number that reads back as the same type: ``12``, ``0.15``, ``1.0e-05``.

    ``digits`` significant digits (17 give the float exactly).
    """
    if integer:
        return str(int(round(value)))
    if not math.isfinite(value):
        raise ValueError(f"not a finite number: {value!r}")
    text = f"{value:.{digits}g}"
    mantissa, e, exponent = text.partition("e")
    if "." not in mantissa:
        mantissa += ".0"
    return mantissa + (e + exponent if e else "")


def _scalar_span(node: yaml.Node, path: Path) -> tuple[int, int] | None:
    for key in path:
        if isinstance(node, yaml.MappingNode):
            for key_node, value_node in node.value:
                if isinstance(key_node, yaml.ScalarNode) and key_node.value == str(key):
                    node = value_node
                    break
            else:
                return None
        elif isinstance(node, yaml.SequenceNode) and isinstance(key, int) \
                and 0 <= key < len(node.value):
            node = node.value[key]
        else:
            return None
    if not isinstance(node, yaml.ScalarNode) or node.style is not None:
        return None
    return node.start_mark.index, node.end_mark.index


def replace_values(text: str, data: Any, values: Mapping[Path, str]) -> str:
    """``text`` with the scalar at each path replaced by the given YAML text.

    Falls back to dumping ``data`` with the values substituted when a path is
    not written in ``text`` as a plain scalar.
    """
    root = yaml.compose(text, Loader=yaml.SafeLoader)
    spans = []
    for path, new in values.items():
        span = _scalar_span(root, path) if root is not None else None
        if span is None:
            parsed = {p: yaml.safe_load(v) for p, v in values.items()}
            return yaml.safe_dump(substitute(data, parsed), sort_keys=False,
                                  default_flow_style=None, width=100)
        spans.append((*span, new))
    for start, end, new in sorted(spans, reverse=True):
        text = text[:start] + new + text[end:]
    return text
