"""The JSON Schema and the Markdown key reference, both generated from :mod:`pct_core.spec.model`.

``docs/spec.md`` is the output of :func:`markdown_reference`; a test fails when
the file and the models disagree, so the documentation cannot drift.
"""

from __future__ import annotations

import types
import typing
from typing import Any

from pydantic import BaseModel
from pydantic_core import PydanticUndefined

from pct_core.control.functions import FunctionRegistry, builtin_functions
from pct_core.spec.model import SHORT_FORMS, HierarchySpec
from pct_core.spec.yaml_lines import MAX_DEPTH, MAX_VALUES

SCHEMA_ID = "https://pctagent.invalid/schema/hierarchy.json"


# The JSON Schema of each short form in pct_core.spec.SHORT_FORMS.
_SHORT_FORMS: dict[str, dict[str, Any]] = {
    "ReferenceInput": {"type": "number", "description": "a constant reference"},
    "ReorganisationErrorWeight": {"type": "number", "minimum": 0, "maximum": 1000,
                                  "description": "one factor at every step"},
    "ReorganisationOverLimit": {"type": "number", "minimum": 0, "maximum": 1000,
                                "description": "one factor at every step, the unit's own "
                                "output limit"},
    "PerceptionInput": {"type": "string", "description": "a single signal name"},
    "OutputSpec": {"enum": builtin_functions().names,
                   "description": "an output function name with its defaults"},
}
assert set(_SHORT_FORMS) == set(SHORT_FORMS)


def json_schema() -> dict[str, Any]:
    """The JSON Schema (draft 2020-12) of a hierarchy YAML file."""
    schema = HierarchySpec.model_json_schema()
    _output_functions_schema(schema, builtin_functions())
    _allow_short_forms(schema)
    return {"$schema": "https://json-schema.org/draft/2020-12/schema", "$id": SCHEMA_ID,
            "title": "pctagent hierarchy", **schema}


def _output_functions_schema(schema: dict[str, Any], functions: FunctionRegistry) -> None:
    """Make ``OutputSpec`` one of the registered functions, each with its own keys."""
    defs = schema.setdefault("$defs", {})
    variants = []
    for entry in functions.entries.values():
        params = entry.params.model_json_schema(ref_template="#/$defs/{model}")
        defs.update(params.pop("$defs", {}))
        required = ["function", *params.get("required", [])]
        if entry.name == "proportional":  # the default function: `function` may be left out
            required.remove("function")
        variants.append({
            "type": "object", "title": entry.name, "description": entry.summary,
            "properties": {"function": {"const": entry.name}, **params.get("properties", {})},
            "required": required, "additionalProperties": False})
    variants.append({  # a plugin's function: its keys are checked by `pct validate`
        "type": "object", "title": "a plugin's function",
        "properties": {"function": {"type": "string", "not": {"enum": functions.names}}},
        "required": ["function"]})
    defs["OutputSpec"] = {"description": defs["OutputSpec"].get("description", ""),
                          "anyOf": variants}


def _allow_short_forms(node: Any) -> None:
    """Rewrite every ``{"$ref": X}`` of a model with a short form into ``anyOf [short, ref]``."""
    if isinstance(node, list):
        for item in node:
            _allow_short_forms(item)
        return
    if not isinstance(node, dict):
        return
    for value in node.values():
        _allow_short_forms(value)
    ref = node.get("$ref", "")
    name = ref.rsplit("/", 1)[-1]
    if name in _SHORT_FORMS:
        del node["$ref"]
        node["anyOf"] = [dict(_SHORT_FORMS[name]), {"$ref": ref}]


def _type_name(annotation: Any) -> str:
    origin = typing.get_origin(annotation)
    args = typing.get_args(annotation)
    if origin is typing.Literal:
        return " \\| ".join(f"`{a}`" for a in args)
    if origin is typing.Annotated:  # a validator that reads another form: the forms written
        written = [getattr(m, "json_schema_input_type", PydanticUndefined) for m in args[1:]]
        written = [w for w in written if w is not PydanticUndefined]
        return _type_name(written[0] if written else args[0])
    if origin in (typing.Union, types.UnionType):
        parts = [_type_name(a) for a in args if a is not type(None)]
        text = " \\| ".join(parts)
        return f"{text} \\| null" if type(None) in args else text
    if origin is dict:
        return f"mapping of {_type_name(args[0])} to {_type_name(args[1])}"
    if origin is list:
        return f"list of {_type_name(args[0])}"
    if origin is tuple:
        return "[" + ", ".join(_type_name(a) for a in args) + "]"
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return f"[{annotation.__name__}](#{annotation.__name__.lower()})"
    return {str: "string", int: "integer", float: "number", bool: "boolean",
            typing.Any: "any"}.get(annotation, getattr(annotation, "__name__", str(annotation)))


def _default(field: Any) -> str:
    if field.default is PydanticUndefined and field.default_factory is None:
        return "**required**"
    value = field.default_factory() if field.default_factory is not None else field.default
    if isinstance(value, BaseModel):
        return "(see its section)"
    if value is None:
        return "null"
    if isinstance(value, bool):
        return str(value).lower()
    if value == {}:
        return "{}"
    if value == "":
        return '`""`'
    return f"`{value}`"


def _bounds(field: Any) -> str:
    """`` (>= 1, <= 64)`` for a field with numeric bounds; empty without."""
    bounds = []
    for item in field.metadata:
        for attr, sign in (("ge", ">="), ("gt", ">"), ("le", "<="), ("lt", "<")):
            value = getattr(item, attr, None)
            if value is not None:
                bounds.append(f"{sign} {value:,}" if isinstance(value, int) else f"{sign} {value}")
    return f" ({', '.join(bounds)})" if bounds else ""


def _models(root: type[BaseModel]) -> list[type[BaseModel]]:
    """``root`` and every model reachable from its fields, in first-seen order."""
    seen: list[type[BaseModel]] = []

    def visit(annotation: Any) -> None:
        if isinstance(annotation, type) and issubclass(annotation, BaseModel):
            if annotation not in seen:
                seen.append(annotation)
                for field in annotation.model_fields.values():
                    visit(field.annotation)
            return
        for arg in typing.get_args(annotation):
            visit(arg)

    visit(root)
    return seen


def _model_summary(annotation: Any) -> str:
    """The first line of a model's docstring, for fields that have no description."""
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return (annotation.__doc__ or "").strip().splitlines()[0]
    return ""


def markdown_reference() -> str:
    """Every key of the format with its type, default and meaning, as Markdown."""
    lines = [
        "# The hierarchy YAML format",
        "",
        "<!-- Generated by `pct schema --markdown` from pct_core/spec/model.py and "
        "pct_core/control/functions.py; a test keeps it in sync. Do not edit by hand. -->",
        "",
        "A hierarchy file describes one complete agent. `pct validate FILE` checks it; "
        "`pct schema` prints the JSON Schema for editor completion. Unknown keys and "
        "duplicate keys are errors. How units connect (fan-in references, the perceptual "
        "hierarchy, levels, the order of one step) is explained in [graph.md](graph.md).",
        "",
        "The format is **strict**: values are never coerced. A number is written as a number "
        "(`0.5`, `1e-3`; an integer is accepted where a number is expected), never as a string "
        "(`\"0.5\"` is refused) or a boolean; an integer (seeds, counts) as an integer; a "
        "boolean as `true` or `false`. NaN and infinities (`.nan`, `.inf`, `1e309`) are "
        "refused everywhere, perception parameters included (their types are checked by the "
        "plugin's own model, see `pct plugins --params`; the built-in ones are strict too). "
        "YAML anchors, aliases and merge keys (`<<: *base`, the mapping's own keys win) may be used; tags other than the "
        "standard `!!str`, `!!int`, `!!float`, `!!bool`, `!!null`, complex keys (`? [a, b]`), "
        f"nesting deeper than {MAX_DEPTH} levels and more than {MAX_VALUES:,} values (aliases "
        "counted at every use) are refused.",
        "",
    ]
    for model in _models(HierarchySpec):
        doc = " ".join((model.__doc__ or "").split())
        lines += [f"## {model.__name__}", "", doc, ""]
        example = getattr(model, "doc_example", "")  # a model's own example (a ClassVar)
        if example:
            lines += [example.strip(), ""]
        lines += [*_table(model), ""]
    lines += ["## Output functions", "",
              "Each is written `output: {function: NAME, ...}` with the keys below beside "
              "`function` (or just `output: NAME` when its defaults suffice). Plugins can add "
              "more (`pct_register_functions`, see docs/graph.md).", ""]
    for entry in builtin_functions().entries.values():
        lines += [f"### `{entry.name}`", "", entry.summary, ""]
        lines += [*_table(entry.params), ""] if entry.params.model_fields else \
            ["No parameters.", ""]
    return "\n".join(lines)


def _table(model: type[BaseModel]) -> list[str]:
    """The key / type / default / meaning table of a model's fields."""
    lines = ["| key | type | default | meaning |", "|---|---|---|---|"]
    for name, field in model.model_fields.items():
        meaning = " ".join((field.description or _model_summary(field.annotation)).split())
        meaning = meaning.replace("|", "\\|")
        lines.append(f"| `{name}` | {_type_name(field.annotation)}{_bounds(field)} | "
                     f"{_default(field)} | {meaning} |")
    return lines
