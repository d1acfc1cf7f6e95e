"""Plugins, examples and docs import the plugin API from one module: ``pct_core.api``."""

from __future__ import annotations

import re

from support import ROOT

IMPORT = re.compile(r"^\s*(?:from|import)\s+(pct_core[\w.]*)", re.MULTILINE)


def core_imports(text: str) -> set[str]:
    return set(IMPORT.findall(text))


def test_built_in_plugins_and_examples_import_only_pct_core_api():
    files = [path for path in (*sorted((ROOT / "plugins").rglob("*.py")),
                               *sorted((ROOT / "docs" / "examples").rglob("*.py")))
             if "build" not in path.parts]  # pip's build copies of an example are not sources
    assert len(files) > 5
    for path in files:
        assert core_imports(path.read_text()) <= {"pct_core.api"}, path


def test_the_plugin_docs_import_only_pct_core_api():
    for name in ("plugins.md", "observing.md"):
        text = (ROOT / "docs" / name).read_text()
        imports = core_imports(text)
        assert imports <= {"pct_core.api"}, (name, imports)
