"""Load YAML into plain Python data while remembering the line of every key.

PyYAML's default constructors lose positions and let a duplicate key silently
overwrite the first one. Here the document is composed into nodes, converted by
hand, and every key path is mapped to its 1-based line, so that later
validation can say *where* a problem is. Duplicate keys are problems.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import yaml

from pct_core.errors import Path, Problem, SpecError


@dataclass
class LocatedData:
    """Parsed YAML data plus the line of each key path (``()`` is the document)."""

    data: Any
    file: str
    lines: dict[Path, int] = field(default_factory=dict)

    def line_of(self, path: Path) -> int | None:
        """The line of ``path``, or of its nearest ancestor that exists in the file."""
        for end in range(len(path), -1, -1):
            line = self.lines.get(tuple(path[:end]))
            if line is not None:
                return line
        return None

    def problem(self, path: Path, message: str) -> Problem:
        return Problem(self.file, self.line_of(path), tuple(path), message)


def load_yaml(text: str, file: str) -> LocatedData:
    """Parse ``text``; raise :class:`SpecError` on syntax errors or duplicate keys."""
    loader = yaml.SafeLoader(text)
    try:
        node = loader.get_single_node()
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line = mark.line + 1 if mark else None
        reason = exc.problem or exc.context or "invalid YAML"
        raise SpecError([Problem(file, line, (), f"YAML syntax error: {reason}")]) from None
    except yaml.YAMLError as exc:
        raise SpecError([Problem(file, None, (), f"YAML error: {exc}")]) from None
    located = LocatedData(None, file, {(): 1})
    problems: list[Problem] = []
    try:
        located.data = _convert(loader, node, (), located, problems) if node is not None else None
    except yaml.YAMLError as exc:
        raise SpecError([Problem(file, None, (), f"YAML error: {exc}")]) from None
    finally:
        loader.dispose()
    if problems:
        raise SpecError(problems)
    return located


def _convert(loader: yaml.SafeLoader, node: yaml.Node, path: Path, located: LocatedData,
             problems: list[Problem]) -> Any:
    if isinstance(node, yaml.MappingNode):
        loader.flatten_mapping(node)
        result: dict[Any, Any] = {}
        for key_node, value_node in node.value:
            key = loader.construct_object(key_node, deep=True)
            line = key_node.start_mark.line + 1
            key_path = (*path, key)
            if key in result:
                first = located.lines.get(key_path)
                problems.append(Problem(located.file, line, key_path,
                                        f"duplicate key (first defined at line {first})"))
                continue
            located.lines[key_path] = line
            result[key] = _convert(loader, value_node, key_path, located, problems)
        return result
    if isinstance(node, yaml.SequenceNode):
        items = []
        for index, item in enumerate(node.value):
            located.lines[(*path, index)] = item.start_mark.line + 1
            items.append(_convert(loader, item, (*path, index), located, problems))
        return items
    return loader.construct_object(node, deep=True)
