"""Hashes of a ``reorganisation:`` section that stay put when a release adds a key.

A `pct reorganise` directory records a hash of the section (``run.json``), and a `pct eval
--agent reorganising` directory mixes one into its spec hash, so that a different section is
refused rather than resumed into the same directory. Earlier releases (0.2, and 0.3 until this
module) hashed the section with every key at its value, defaults included. A release that adds
a key (with a default that plays as before) then changed the hash of every section, and a
directory written by the earlier release was refused as another run, though nothing the user
wrote had changed.

:func:`section_hash` hashes only the keys set to something other than their default, which a
new key leaves alone (and writing a default out, e.g. ``tumble: rises``, is the same run as
leaving it out). A directory recorded the old way is recognised through :func:`legacy_texts`:
today's full dump, with up to :data:`MAX_LEGACY_KEYS` of its keys that hold their defaults
left out, as an earlier release dumped it. A default never changes what a section does, so a
match is the same section.
"""

from __future__ import annotations

import copy
import hashlib
import json
from collections.abc import Iterator
from itertools import combinations
from typing import Any

from pydantic import BaseModel

MAX_LEGACY_KEYS = 4
"""At most this many keys added since the run was written (each at its default) are left out
when a directory recorded the old way is matched: a handful per release, and the search stays
a few thousand hashes."""

KeyPath = tuple[str, ...]
"""A key inside the section: ("gate", "outside")."""


def digest(text: str) -> str:
    """The 16 hex digits a results directory records of ``text``."""
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def _text(data: Any) -> str:
    return json.dumps(data, sort_keys=True)


def section_text(section: BaseModel) -> str:
    """The keys ``section`` sets to something other than their defaults, as JSON."""
    return _text(section.model_dump(mode="json", exclude_defaults=True))


def section_hash(section: BaseModel) -> str:
    """The hash of :func:`section_text`."""
    return digest(section_text(section))


def _default_paths(model: BaseModel, prefix: KeyPath = ()) -> Iterator[KeyPath]:
    """The keys of ``model`` (nested sections included) that hold their non-None defaults."""
    for name, info in type(model).model_fields.items():
        value = getattr(model, name)
        if isinstance(value, BaseModel):
            yield from _default_paths(value, (*prefix, name))
        elif value is not None and not info.is_required() and \
                value == info.get_default(call_default_factory=True):
            yield (*prefix, name)


def _without(data: dict[str, Any], paths: tuple[KeyPath, ...]) -> dict[str, Any]:
    trimmed = copy.deepcopy(data)
    for path in paths:
        node = trimmed
        for key in path[:-1]:
            node = node.get(key, {}) if isinstance(node, dict) else {}
        if isinstance(node, dict):
            node.pop(path[-1], None)
    return trimmed


def legacy_texts(section: BaseModel) -> Iterator[str]:
    """``section`` as an earlier release may have dumped it: first its full dump (every key,
    defaults included, None left out), then that with up to :data:`MAX_LEGACY_KEYS` of the
    keys that hold their defaults left out, as keys added since would be."""
    full = section.model_dump(mode="json", exclude_none=True)
    paths = list(_default_paths(section))
    for count in range(min(len(paths), MAX_LEGACY_KEYS) + 1):
        for left_out in combinations(paths, count):
            yield _text(_without(full, left_out))


def matches_legacy(section: BaseModel, recorded: object, prefix: str = "") -> bool:
    """Whether ``recorded`` is the hash of ``prefix`` and one of :func:`legacy_texts`: the
    section as an earlier release hashed it."""
    if not isinstance(recorded, str):
        return False
    return any(digest(prefix + text) == recorded for text in legacy_texts(section))


__all__ = ["MAX_LEGACY_KEYS", "digest", "legacy_texts", "matches_legacy", "section_hash",
           "section_text"]
