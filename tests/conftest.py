"""Fixtures shared by all tests (helpers to import are in support.py)."""

from __future__ import annotations

from pathlib import Path

import pytest


@pytest.fixture
def write_yaml(tmp_path: Path):
    """Write YAML text to a file in the test's directory and return its path."""
    def write(text: str, name: str = "spec.yaml") -> Path:
        path = tmp_path / name
        path.write_text(text, encoding="utf-8")
        return path
    return write


@pytest.fixture(scope="session")
def crashy_site(tmp_path_factory):
    """The test plugin that crashes one episode (tests/eval/eval_support.py), installed once for
    every module of this test process that plays it."""
    from eval_support import install_crashy

    return install_crashy(tmp_path_factory.mktemp("crashy"))
