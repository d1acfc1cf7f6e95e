"""Load YAML into plain Python data while remembering the line of every key.

PyYAML's default constructors lose positions, let a duplicate key silently
overwrite the first one, recurse once per nesting level, and expand aliases
without limit. Here the document is built from PyYAML's event stream (its
scanner and parser, which do not recurse) with an explicit stack, and every
key path is mapped to its 1-based line, so that later validation can say
*where* a problem is.

What a spec file may contain, and what it may not (each a one-line problem):

- one document of plain mappings, sequences and scalars, resolved as PyYAML's
  safe loader resolves them, and the standard tags ``!!str``, ``!!int``,
  ``!!float``, ``!!bool``, ``!!null``, ``!!seq``, ``!!map``; other tags are
  refused;
- no duplicate keys; keys are single values (no ``? [a, b]`` complex keys);
- merge keys (``<<: *base`` or ``<<: [*a, *b]``), where the mapping's own
  keys win over merged ones and earlier merged mappings over later ones, as
  the YAML merge-key type specifies;
- anchors and aliases, but no alias inside the node it names (a cycle), no
  nesting deeper than :data:`MAX_DEPTH`, and at most :data:`MAX_VALUES` values
  with every alias counted at each use (which stops "billion laughs" bombs).
"""

from __future__ import annotations

import copy
import re
from dataclasses import dataclass, field
from functools import lru_cache
from typing import Any

import yaml

from pct_core.errors import Path, Problem, SpecError
from pct_core.spec.switches import SWITCH, file_path

MAX_DEPTH = 50
"""Deepest nesting of mappings and sequences a spec may use (the shipped ones use 5)."""

MAX_VALUES = 100_000
"""Most values (scalars, mappings, sequences) a spec may hold, aliases counted at every use."""

_CORE = "tag:yaml.org,2002:"
_SCALAR_TAGS = {_CORE + name for name in ("str", "int", "float", "bool", "null")}
_MERGE_TAG = _CORE + "merge"
_ALLOWED_TAGS = "no tag, or !!str, !!int, !!float, !!bool, !!null, !!seq, !!map"


@dataclass
class LocatedData:
    """Parsed YAML data plus the line of each key path (``()`` is the document)."""

    data: Any
    file: str
    lines: dict[Path, int] = field(default_factory=dict)
    text: str | None = None
    """The YAML text it was parsed from (None: built from data), so a command that rewrites
    values in the file (``pct tune``, ``pct reorganise``) need not read it again."""

    def line_of(self, path: Path) -> int | None:
        """The line of ``path``, or of its nearest ancestor that exists in the file."""
        for end in range(len(path), -1, -1):
            line = self.lines.get(tuple(path[:end]))
            if line is not None:
                return line
        return None

    def problem(self, path: Path, message: str) -> Problem:
        path = self.file_path(tuple(path))
        return Problem(self.file, self.line_of(path), path, message)

    def file_path(self, path: Path) -> Path:
        """``path`` in the model as the file writes it: a unit written as a switch holds its
        perception, reference and output under ``switch`` (:mod:`pct_core.spec.switches`)."""
        if len(path) >= 3 and path[0] == "units" and isinstance(self.data, dict):
            units = self.data.get("units")
            unit = units.get(path[1]) if isinstance(units, dict) else None
            if isinstance(unit, dict) and SWITCH in unit:
                return (*path[:2], *file_path(unit, tuple(path[2:])))
        return path


def load_yaml(text: str, file: str) -> LocatedData:
    """Parse ``text``; raise :class:`SpecError` listing every problem found.

    The result is a pure function of ``text`` and ``file``, and parsing is PyYAML's pure-Python
    parser (a few tens of ms for a shipped spec), so the last texts parsed are remembered and
    each call gets its own copy of their data (a failure is not remembered).
    """
    if len(text) > MEMO_CHARS:  # a spec no one writes by hand: parsed, not remembered
        return _parse(text, file)
    parsed = _parsed(text, file)
    return LocatedData(copy.deepcopy(parsed.data), file, dict(parsed.lines), text)


MEMO_CHARS = 64 * 1024
"""Texts up to this long are remembered (the shipped specs are under 10 KiB); with at most
:data:`MEMO_TEXTS` of them (each at most :data:`MAX_VALUES` values) the memo stays small
whatever a process reads."""

MEMO_TEXTS = 32
"""Enough for every spec of a `pct bench` table (22 files now), each read several times: by the
manifest's check, the evaluation, the random agent's and the table's."""


@lru_cache(maxsize=MEMO_TEXTS)
def _parsed(text: str, file: str) -> LocatedData:
    return _parse(text, file)


def _parse(text: str, file: str) -> LocatedData:
    located = LocatedData(None, file, {(): 1}, text)
    try:
        loader = _SpecLoader(text)
    except yaml.reader.ReaderError as exc:  # a character YAML does not allow, e.g. NUL
        raise SpecError([_reader_problem(exc, text, file)]) from None
    builder = _Builder(loader, located)
    try:
        builder.run()
    except yaml.reader.ReaderError as exc:
        raise SpecError([_reader_problem(exc, text, file)]) from None
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line = mark.line + 1 if mark else None
        reason = exc.problem or exc.context or "invalid YAML"
        raise SpecError([Problem(file, line, (), f"YAML syntax error: {reason}")]) from None
    except yaml.YAMLError as exc:
        raise SpecError([Problem(file, None, (), f"YAML error: {exc}")]) from None
    except _Fatal:
        pass
    finally:
        loader.dispose()
    if builder.problems:
        raise SpecError(builder.problems)
    return located


def _reader_problem(exc: yaml.reader.ReaderError, text: str, file: str) -> Problem:
    character = exc.character
    code = ord(character) if isinstance(character, str) else int(character)
    line = text.count("\n", 0, max(exc.position, 0)) + 1
    return Problem(file, line, (), f"YAML error: character #x{code:04x} is not allowed in "
                   f"YAML ({exc.reason}); is this a text file?")


class _SpecLoader(yaml.SafeLoader):
    """PyYAML's safe loader, also reading exponent forms (``1e-3``, ``2E6``) as numbers.

    YAML 1.1 (PyYAML) makes ``1e-3`` a string; YAML 1.2 and JSON make it a number,
    which is what anybody writing a gain means.
    """


_SpecLoader.add_implicit_resolver(
    _CORE + "float", re.compile(r"^[-+]?[0-9][0-9_]*(?:\.[0-9_]*)?[eE][-+]?[0-9]+$"),
    list("-+0123456789"))


class _Fatal(Exception):
    """Stop building: a problem after which the rest of the document cannot be trusted."""


_NO_KEY = object()  # a mapping frame waiting for its next key
_SKIP = object()  # the next value belongs to a key already reported as a problem
_MERGE = object()  # the next value is the value of a merge key ``<<``


@dataclass
class _Frame:
    """A mapping or sequence being built."""

    value: Any  # dict or list
    path: Path | None  # None: not recorded (inside a skipped value or a complex key)
    anchor: str | None
    line: int
    size: int = 1
    key: Any = _NO_KEY
    key_line: int = 0
    merges: list[tuple[dict, int]] = field(default_factory=list)


class _Builder:
    """Turns the event stream of one document into data, lines and problems."""

    def __init__(self, loader: _SpecLoader, located: LocatedData) -> None:
        self.loader = loader
        self.located = located
        self.problems: list[Problem] = []
        self.stack: list[_Frame] = []
        self.anchors: dict[str, tuple[Any, int]] = {}
        self.open_anchors: set[str] = set()
        self.values = 0
        self.documents = 0

    def problem(self, line: int | None, path: Path | None, message: str) -> None:
        self.problems.append(Problem(self.located.file, line, tuple(path or ()), message))

    def fatal(self, line: int | None, path: Path | None, message: str) -> None:
        self.problem(line, path, message)
        raise _Fatal

    def run(self) -> None:
        loader = self.loader
        while loader.check_event():
            event = loader.get_event()
            line = event.start_mark.line + 1 if event.start_mark else None
            if isinstance(event, yaml.DocumentStartEvent):
                self.documents += 1
                if self.documents > 1:
                    self.fatal(line, (), "a spec file holds one YAML document; a second one "
                               "starts here")
            elif isinstance(event, yaml.ScalarEvent):
                self.scalar(event, line)
            elif isinstance(event, (yaml.SequenceStartEvent, yaml.MappingStartEvent)):
                self.start(event, line)
            elif isinstance(event, (yaml.SequenceEndEvent, yaml.MappingEndEvent)):
                self.end()
            elif isinstance(event, yaml.AliasEvent):
                self.alias(event, line)

    # --- where a new value goes -------------------------------------------

    def child_path(self) -> Path | None:
        """The key path of the value that starts now (``None``: not recorded)."""
        if not self.stack:
            return ()
        parent = self.stack[-1]
        if parent.path is None:
            return None
        if isinstance(parent.value, list):
            return (*parent.path, len(parent.value))
        if parent.key is _NO_KEY or parent.key is _SKIP or parent.key is _MERGE:
            return None
        return (*parent.path, parent.key)

    def count(self, size: int, line: int | None) -> None:
        self.values += size
        if self.values > MAX_VALUES:
            self.fatal(line, self.child_path(), f"more than {MAX_VALUES} values, counting "
                       "every use of an alias (an alias bomb?)")

    def add(self, value: Any, size: int, line: int | None, *, is_key_candidate: bool = True,
            merge_key: bool = False) -> None:
        """Put a finished value into the mapping or sequence being built (or the document)."""
        if not self.stack:
            self.located.data = value
            return
        parent = self.stack[-1]
        parent.size += size
        if isinstance(parent.value, list):
            if parent.path is not None:
                self.located.lines[(*parent.path, len(parent.value))] = line or 0
            parent.value.append(value)
            return
        if parent.key is _NO_KEY:
            self.take_key(parent, value, line, is_key_candidate, merge_key)
            return
        key, parent.key = parent.key, _NO_KEY
        if key is _SKIP:
            return
        if key is _MERGE:
            self.take_merge(parent, value, parent.key_line)
            return
        parent.value[key] = value

    def take_key(self, parent: _Frame, key: Any, line: int | None, is_scalar: bool,
                 merge_key: bool) -> None:
        path = (*(parent.path or ()), key) if is_scalar else parent.path
        if merge_key:
            parent.key, parent.key_line = _MERGE, line or 0
        elif not is_scalar:
            kind = "a mapping" if isinstance(key, dict) else "a sequence"
            self.problem(line, path, f"a key must be a single value, not {kind} "
                         "(complex keys `? ...` are not supported)")
            parent.key = _SKIP
        elif key in parent.value:
            first = self.located.lines.get(path) if parent.path is not None else None
            self.problem(line, path, "duplicate key" + (f" (first defined at line {first})"
                                                        if first else ""))
            parent.key = _SKIP
        else:
            parent.key, parent.key_line = key, line or 0
            if parent.path is not None:
                self.located.lines[path] = line or 0

    def take_merge(self, parent: _Frame, value: Any, line: int) -> None:
        sources = value if isinstance(value, list) else [value]
        if not sources or not all(isinstance(s, dict) for s in sources):
            shown = ("a sequence holding other values" if isinstance(value, list)
                     else _short(value) if isinstance(value, str) else repr(value)[:40])
            self.problem(line, (*(parent.path or ()), "<<"), "a merge key `<<` takes a mapping "
                         f"or a sequence of mappings, got {shown}")
            return
        parent.merges.extend((source, line) for source in sources)

    # --- events ------------------------------------------------------------

    def tag_of(self, event: Any, kind: type[yaml.Node], line: int | None) -> str | None:
        """The resolved tag of a node; ``None`` (after a problem) for a refused tag."""
        tag = event.tag
        if tag is None or tag == "!":
            implicit = event.implicit if isinstance(event, yaml.ScalarEvent) else (True, True)
            return self.loader.resolve(kind, getattr(event, "value", None), implicit)
        expected = {yaml.ScalarNode: _SCALAR_TAGS, yaml.SequenceNode: {_CORE + "seq"},
                    yaml.MappingNode: {_CORE + "map"}}[kind]
        if tag not in expected:
            shown = "!!" + tag[len(_CORE):] if tag.startswith(_CORE) else tag
            self.problem(line, self.child_path(), f"unsupported YAML tag {shown!r} "
                         f"(allowed: {_ALLOWED_TAGS})")
            return None
        return tag

    def scalar(self, event: yaml.ScalarEvent, line: int | None) -> None:
        self.count(1, line)
        tag = self.tag_of(event, yaml.ScalarNode, line)
        awaiting_key = bool(self.stack) and isinstance(self.stack[-1].value, dict) \
            and self.stack[-1].key is _NO_KEY
        if tag == _MERGE_TAG and awaiting_key:
            self.add("<<", 1, line, merge_key=True)
            return
        value: Any = event.value  # other resolved tags (timestamps, `=`) stay text
        if tag in _SCALAR_TAGS:
            node = yaml.ScalarNode(tag, event.value, event.start_mark, event.end_mark,
                                   event.style)
            try:
                value = self.loader.yaml_constructors[tag](self.loader, node)
            except Exception as exc:  # PyYAML's own constructor refused this text
                self.problem(line, self.child_path(), f"cannot read {_short(event.value)} as "
                             f"!!{tag[len(_CORE):]}: "
                             f"{' '.join(str(exc).split()) or type(exc).__name__}")
                value = None
        if event.anchor is not None:
            self.anchors[event.anchor] = (value, 1)
        self.add(value, 1, line)

    def start(self, event: yaml.CollectionStartEvent, line: int | None) -> None:
        self.count(1, line)
        is_map = isinstance(event, yaml.MappingStartEvent)
        self.tag_of(event, yaml.MappingNode if is_map else yaml.SequenceNode, line)
        path = self.child_path()
        if len(self.stack) >= MAX_DEPTH:
            self.fatal(line, path[:2] if path else path, f"nested deeper than {MAX_DEPTH} levels")
        if event.anchor is not None:
            self.open_anchors.add(event.anchor)
        self.stack.append(_Frame({} if is_map else [], path, event.anchor, line or 0))

    def end(self) -> None:
        frame = self.stack.pop()
        value = frame.value
        if frame.merges:
            merged: dict[Any, Any] = {}
            for source, line in frame.merges:  # earlier sources win, the mapping's own keys last
                for key, item in source.items():
                    if key not in merged and key not in value:
                        merged[key] = item
                        if frame.path is not None:
                            self.located.lines.setdefault((*frame.path, key), line)
            value = {**merged, **value}
        if frame.anchor is not None:
            self.open_anchors.discard(frame.anchor)
            self.anchors[frame.anchor] = (value, frame.size)
        self.add(value, frame.size, frame.line, is_key_candidate=False)

    def alias(self, event: yaml.AliasEvent, line: int | None) -> None:
        name = event.anchor
        if name in self.open_anchors:
            self.fatal(line, self.child_path(), f"alias *{name} is inside the node &{name} it "
                       "refers to (a recursive alias)")
        if name not in self.anchors:
            self.problem(line, self.child_path(), f"alias *{name} refers to no anchor &{name} "
                         "defined before it")
            self.add(None, 1, line)
            return
        value, size = self.anchors[name]
        self.count(size, line)
        self.add(value, size, line, is_key_candidate=not isinstance(value, (dict, list)))


def _short(text: str, limit: int = 40) -> str:
    """``text`` quoted, cut to ``limit`` characters."""
    return repr(text if len(text) <= limit else text[:limit] + "...")
