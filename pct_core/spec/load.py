"""Read a hierarchy YAML file into a validated :class:`~pct_core.spec.HierarchySpec`.

Structure and types are checked by the pydantic models; every pydantic error is
rewritten as a :class:`~pct_core.errors.Problem` with the file, line and
dotted key, and, where the fix is a choice, the allowed values.
"""

from __future__ import annotations

import types
import typing
from dataclasses import dataclass
from pathlib import Path as FilePath
from typing import Any

from pydantic import BaseModel, ValidationError

from pct_core.errors import Path, Problem, SpecError, allowed
from pct_core.paths import InputFileError, read_text_file
from pct_core.spec.model import SHORT_FORMS, HierarchySpec
from pct_core.spec.yaml_lines import LocatedData, load_yaml


@dataclass(frozen=True)
class LoadedSpec:
    """A structurally valid spec and where each of its keys is in the file."""

    spec: HierarchySpec
    located: LocatedData

    @property
    def file(self) -> str:
        return self.located.file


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
    try:
        spec = HierarchySpec.model_validate(located.data)
    except ValidationError as exc:
        raise SpecError(pydantic_problems(exc, located, HierarchySpec)) from None
    return LoadedSpec(spec, located)


def pydantic_problems(exc: ValidationError, located: LocatedData, root: type[BaseModel],
                      prefix: Path = ()) -> list[Problem]:
    """Turn a pydantic ValidationError into line-numbered problems."""
    problems = []
    for error in exc.errors(include_url=False):
        loc = tuple(error["loc"])
        path = (*prefix, *loc)
        problems.append(located.problem(path, _message(error, root, loc)))
    return problems


def _message(error: dict[str, Any], root: type[BaseModel], loc: tuple) -> str:
    kind = error["type"]
    ctx = error.get("ctx") or {}
    if kind == "extra_forbidden":
        return "unknown key" + allowed(_fields_at(root, loc[:-1]))
    if kind == "missing":
        return "missing required key"
    if kind == "literal_error":
        options = [o.strip().strip("'") for o in str(ctx.get("expected", "")).replace(" or ", ", ").split(",")]
        return f"invalid value {error.get('input')!r}" + allowed(o for o in options if o)
    if kind == "value_error":
        return str(ctx.get("error", error["msg"]))
    if kind in ("model_type", "model_attributes_type", "dict_type"):
        model = _model_of_loc(root, loc)
        short = SHORT_FORMS.get(model.__name__) if model is not None else None
        fields = _fields_at(root, loc)
        what = f"expected {short} or a mapping" if short else "expected a mapping"
        return f"{what}, got {error.get('input')!r}" + (allowed(fields) if fields else "")
    if kind == "string_pattern_mismatch":
        return f"invalid name {error.get('input')!r} (allowed: letters, digits and _, not starting with a digit)"
    message = error["msg"]
    if "input" in error and not isinstance(error["input"], (dict, list)):
        message += f" (got {error['input']!r})"
    return message[0].lower() + message[1:] if message else message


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
