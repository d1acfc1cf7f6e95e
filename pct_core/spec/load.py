"""Read a hierarchy YAML file into a validated :class:`~pct_core.spec.HierarchySpec`.

Structure and types are checked by the pydantic models; every pydantic error is
rewritten as a :class:`~pct_core.errors.Problem` with the file, line and
dotted key, and, where the fix is a choice, the allowed values.
"""

from __future__ import annotations

import math
import types
import typing
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path as FilePath
from typing import Any

from pydantic import BaseModel, ValidationError

from pct_core.errors import Path, Problem, SpecError, allowed
from pct_core.paths import InputFileError, read_text_file
from pct_core.spec.model import PATTERN_MEANINGS, SHORT_FORMS, HierarchySpec
from pct_core.spec.yaml_lines import LocatedData, load_yaml


@dataclass(frozen=True)
class LoadedSpec:
    """A structurally valid spec and where each of its keys is in the file."""

    spec: HierarchySpec
    located: LocatedData

    @property
    def file(self) -> str:
        return self.located.file

    @property
    def text(self) -> str:
        """The YAML text the spec was read from (read again only for a spec built from data)."""
        if self.located.text is not None:
            return self.located.text
        try:
            return read_text_file(self.file, kind="YAML file")
        except InputFileError as exc:
            raise SpecError([Problem(self.file, None, (), str(exc))]) from None


def read_spec_file(path: str | FilePath) -> LocatedData:
    """Read and parse the YAML of a spec file (syntax and duplicate keys only)."""
    name = str(path)
    try:
        text = read_text_file(path, kind="YAML file")
    except InputFileError as exc:
        raise SpecError([Problem(name, None, (), str(exc))]) from None
    return load_yaml(text, name)


def load_spec(path: str | FilePath) -> LoadedSpec:
    """Parse and structurally validate the spec at ``path``; raise :class:`SpecError`."""
    return parse_spec(read_spec_file(path))


def parse_spec(located: LocatedData) -> LoadedSpec:
    """Validate already-parsed YAML data against :class:`HierarchySpec`."""
    if not isinstance(located.data, dict):
        raise SpecError([located.problem((), "the file must be a mapping of keys "
                                         "(name, env, perception, units, actuator, run)")])
    non_finite = [located.problem(path, f"expected a finite number, got {value!r}")
                  for path, value in non_finite_paths(located.data)]
    if non_finite:  # anywhere: the models', the output functions' and the plugins' parameters
        raise SpecError(non_finite)
    try:
        spec = HierarchySpec.model_validate(located.data)
    except ValidationError as exc:
        raise SpecError(pydantic_problems(exc, located, HierarchySpec)) from None
    return LoadedSpec(spec, located)


def non_finite_paths(data: Any) -> Iterator[tuple[Path, float]]:
    """The key path and value of every NaN or infinite number in parsed YAML data."""
    stack: list[tuple[Path, Any]] = [((), data)]
    while stack:
        path, value = stack.pop()
        if isinstance(value, float) and not math.isfinite(value):
            yield path, value
        elif isinstance(value, dict):
            stack.extend(((*path, k), v) for k, v in reversed(list(value.items())))
        elif isinstance(value, list):
            stack.extend(((*path, i), v) for i, v in reversed(list(enumerate(value))))


def pydantic_problems(exc: ValidationError, located: LocatedData, root: type[BaseModel],
                      prefix: Path = ()) -> list[Problem]:
    """Turn a pydantic ValidationError into line-numbered problems."""
    problems = []
    for error in exc.errors(include_url=False):
        loc = tuple(error["loc"])
        path = (*prefix, *loc)
        problems.append(located.problem(path, _message(error, root, loc)))
    return problems


_EXPECTED = {"float_type": "a number", "int_type": "an integer", "bool_type": "true or false",
             "string_type": "a string", "tuple_type": "a list", "list_type": "a list"}
"""What a strict type error expected, by pydantic error type."""


def describe_value(value: Any) -> str:
    """A YAML value as an error message names it: ``the string '0.5'``, ``the boolean true``."""
    if value is None:
        return "null (no value)"
    if isinstance(value, bool):
        return f"the boolean {str(value).lower()}"
    if isinstance(value, str):
        return f"the string {short_repr(value)}"
    if isinstance(value, int):
        digits = len(str(abs(value))) if value.bit_length() < 10_000 else None
        if digits is not None and digits <= 20:
            return f"the integer {value}"
        return f"an integer of {digits or 'thousands of'} digits"
    if isinstance(value, float):
        return f"the number {value!r}"
    if isinstance(value, dict):
        return "a mapping"
    if isinstance(value, (list, tuple)):
        return "a list"
    return f"a {type(value).__name__} ({short_repr(value)})"


def short_repr(value: Any, limit: int = 60) -> str:
    """``repr(value)``, cut to about ``limit`` characters for a one-line message."""
    try:
        text = repr(value)
    except ValueError:  # an int too long to print
        text = f"<{type(value).__name__}>"
    return text if len(text) <= limit else text[:limit] + "..."


def _message(error: dict[str, Any], root: type[BaseModel], loc: tuple) -> str:
    kind = error["type"]
    ctx = error.get("ctx") or {}
    given = error.get("input")
    if kind == "extra_forbidden":
        return "unknown key" + allowed(_fields_at(root, loc[:-1]))
    if kind == "missing":
        return "missing required key"
    if kind == "literal_error":
        options = [o.strip().strip("'") for o in str(ctx.get("expected", "")).replace(" or ", ", ").split(",")]
        return f"invalid value {short_repr(given)}" + allowed(o for o in options if o)
    if kind == "value_error":
        return str(ctx.get("error", error["msg"]))
    if kind in ("model_type", "model_attributes_type", "dict_type"):
        model = _model_of_loc(root, loc)
        short = SHORT_FORMS.get(model.__name__) if model is not None else None
        fields = _fields_at(root, loc)
        what = f"expected {short} or a mapping" if short else "expected a mapping"
        return f"{what}, got {describe_value(given)}" + (allowed(fields) if fields else "")
    if kind in _EXPECTED:
        if kind == "float_type" and isinstance(given, int) and not isinstance(given, bool):
            return f"expected a number, got {describe_value(given)}, too large for a number"
        return f"expected {_EXPECTED[kind]}, got {describe_value(given)}"
    if kind == "finite_number":
        return f"expected a finite number, got {given!r}"
    if kind in _BOUND_KINDS:
        return f"{short_repr(given)} is out of range (allowed: {_range_text(root, loc, kind, ctx)})"
    if kind == "string_pattern_mismatch":
        meaning = PATTERN_MEANINGS.get(str(ctx.get("pattern")), f"the pattern {ctx.get('pattern')}")
        return f"invalid name {short_repr(given)} (allowed: {meaning})"
    message = error["msg"]
    if "input" in error and not isinstance(given, (dict, list)):
        message += f" (got {short_repr(given)})"
    return message[0].lower() + message[1:] if message else message


_BOUND_KINDS = {"greater_than_equal": "ge", "greater_than": "gt", "less_than_equal": "le",
                "less_than": "lt"}
"""Pydantic's error types for a number out of its field's bounds, by the bound they break."""


def _range_text(root: type[BaseModel], loc: tuple, kind: str, ctx: dict[str, Any]) -> str:
    """The allowed range of the number at ``loc``: ``1 to 64``, ``at least 0``, ``more than 0``.

    Both bounds come from the field's constraints when the field can be found, so a value
    that breaks one bound is told the other too; else only the broken bound (from pydantic's
    error context) is named.
    """
    bounds = _field_bounds(root, loc)
    bounds.setdefault(_BOUND_KINDS[kind], next(iter(ctx.values()), "?"))
    low = ("ge", bounds["ge"]) if "ge" in bounds else ("gt", bounds["gt"]) if "gt" in bounds else None
    high = ("le", bounds["le"]) if "le" in bounds else ("lt", bounds["lt"]) if "lt" in bounds else None
    if low and high and low[0] == "ge" and high[0] == "le":
        return f"{low[1]} to {high[1]}"
    words = {"ge": "at least", "gt": "more than", "le": "at most", "lt": "less than"}
    return " and ".join(f"{words[bound[0]]} {bound[1]}" for bound in (low, high) if bound)


def _field_bounds(root: type[BaseModel], loc: tuple) -> dict[str, Any]:
    """``{"ge": 1, "le": 64}``: the numeric bounds declared on the field at ``loc``, if found."""
    model = _model_of_loc(root, loc[:-1]) if loc else None
    if model is None or not isinstance(loc[-1], str) or loc[-1] not in model.model_fields:
        return {}
    bounds: dict[str, Any] = {}
    for constraint in model.model_fields[loc[-1]].metadata:
        for op in ("ge", "gt", "le", "lt"):
            value = getattr(constraint, op, None)
            if value is not None:
                bounds[op] = value
    return bounds


def _fields_at(root: type[BaseModel], loc: tuple) -> list[str]:
    """Names of the fields allowed at ``loc`` inside model ``root``."""
    model = _model_of_loc(root, loc)
    return list(model.model_fields) if model is not None else []


def _model_of_loc(root: type[BaseModel], loc: tuple) -> type[BaseModel] | None:
    """The model class that validates the value at ``loc`` inside ``root``, if any."""
    annotation: Any = root
    for part in loc:
        model = _model_of(annotation)
        if model is not None and isinstance(part, str) and part in model.model_fields:
            annotation = model.model_fields[part].annotation
            continue
        args = [a for a in typing.get_args(annotation) if a is not type(None)]
        origin = typing.get_origin(annotation)
        if origin in (typing.Union, types.UnionType) and len(args) == 1:  # X | None
            annotation = args[0]
            args = list(typing.get_args(annotation))
            origin = typing.get_origin(annotation)
        if origin is typing.Annotated:  # a type with a validator: the type it validates
            annotation = args[0]
            args = list(typing.get_args(annotation))
            origin = typing.get_origin(annotation)
        if origin is dict and len(args) == 2:
            annotation = args[1]
        elif origin in (list, tuple) and args:
            annotation = args[0]
        else:
            return None
    return _model_of(annotation)


def _model_of(annotation: Any) -> type[BaseModel] | None:
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return annotation
    if typing.get_origin(annotation) in (typing.Union, types.UnionType):
        for arg in typing.get_args(annotation):
            if isinstance(arg, type) and issubclass(arg, BaseModel):
                return arg
    return None
