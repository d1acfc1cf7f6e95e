"""Real plugin distributions for tests: written to disk, then installed with pip.

Installing into a ``--target`` directory that a test puts on PYTHONPATH makes
the distribution's ``pctagent`` entry points visible to `pct` exactly as a
third-party plugin installed in the environment would be, without changing
the test environment itself. Each project is built from a private copy, so the
repository's own example directories get no ``build/`` or ``*.egg-info`` and two
test processes installing the same example (``pytest -n``) never share a build.
"""

from __future__ import annotations

import shutil
import subprocess
import sys
import tempfile
import textwrap
from pathlib import Path


def make_distribution(root: Path, name: str, module_source: str, version: str = "9.9.9") -> Path:
    """A minimal project named ``name`` whose ``pctagent`` entry point is its one module."""
    project = root / name
    package = name.replace("-", "_")
    (project / package).mkdir(parents=True)
    (project / package / "__init__.py").write_text(textwrap.dedent(module_source))
    (project / "pyproject.toml").write_text(textwrap.dedent(f"""\
        [build-system]
        requires = ["setuptools>=61"]
        build-backend = "setuptools.build_meta"
        [project]
        name = "{name}"
        version = "{version}"
        [project.entry-points.pctagent]
        {package} = "{package}"
        [tool.setuptools]
        packages = ["{package}"]
    """))
    return project


def pip_install(target: Path, *projects: Path) -> Path:
    """Install ``projects`` (no dependencies, no build isolation) into ``target``; return it."""
    with tempfile.TemporaryDirectory(prefix="pct-build-") as scratch:
        copies = []
        for index, project in enumerate(projects):
            copy = Path(scratch) / f"{index}-{project.name}"
            shutil.copytree(project, copy, ignore=shutil.ignore_patterns(
                "build", "*.egg-info", "__pycache__"))
            copies.append(copy)
        subprocess.run([sys.executable, "-m", "pip", "install", "--quiet", "--no-deps",
                        "--no-build-isolation", "--disable-pip-version-check", "--target",
                        str(target), *map(str, copies)], check=True, capture_output=True)
    return target
