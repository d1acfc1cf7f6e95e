"""Real plugin distributions for tests: written to disk, then installed into a directory.

Installing into a ``--target`` directory that a test puts on PYTHONPATH makes
the distribution's ``pctagent`` entry points visible to `pct` exactly as a
third-party plugin installed in the environment would be, without changing
the test environment itself.

Two ways in. :func:`pip_install` builds and installs any project with pip: for the projects
whose installing is what a test checks (the documented examples, `pct new`'s scaffold, a
plugin of an earlier release). Each is built from a private copy, so the repository's own
example directories get no ``build/`` or ``*.egg-info`` and two test processes installing the
same example (``pytest -n``) never share a build. :func:`install_made` installs the one-module
projects :func:`make_distribution` writes (the broken and crashing plugins the fault tests
need) by writing the files pip writes for them: the package and its ``.dist-info``
(``METADATA``, ``entry_points.txt``, ``top_level.txt``, ``RECORD``...), which is all that entry
point discovery reads. That skips pip's build, about 1-2 CPU-seconds a project;
tests/core/test_plugins.py checks that the two give the same installed distribution.
"""

from __future__ import annotations

import base64
import hashlib
import shutil
import subprocess
import sys
import tempfile
import textwrap
import tomllib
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


def install_made(target: Path, *projects: Path) -> Path:
    """Install projects written by :func:`make_distribution` into ``target`` as ``pip install
    --target`` does (the same files, less pip's build); return ``target``."""
    for project in projects:
        meta = tomllib.loads((project / "pyproject.toml").read_text())["project"]
        name, version = meta["name"], meta["version"]
        package = name.replace("-", "_")
        shutil.copytree(project / package, target / package, dirs_exist_ok=True,
                        ignore=shutil.ignore_patterns("__pycache__"))
        info = target / f"{package}-{version}.dist-info"
        info.mkdir(parents=True, exist_ok=True)
        entry_points = "".join(f"{k} = {v}\n" for k, v in meta["entry-points"]["pctagent"].items())
        files = {
            "INSTALLER": "pip\n",
            "METADATA": f"Metadata-Version: 2.4\nName: {name}\nVersion: {version}\n",
            "REQUESTED": "",
            "WHEEL": "Wheel-Version: 1.0\nGenerator: tests/distributions.py\n"
                     "Root-Is-Purelib: true\nTag: py3-none-any\n\n",
            "entry_points.txt": f"[pctagent]\n{entry_points}",
            "top_level.txt": f"{package}\n",
        }
        for file_name, text in files.items():
            (info / file_name).write_text(text)
        installed = [path for path in sorted((target / package).rglob("*")) if path.is_file()]
        installed += [info / file_name for file_name in files]
        record = [f"{path.relative_to(target).as_posix()},{_digest(path)},{path.stat().st_size}"
                  for path in installed]
        (info / "RECORD").write_text("\n".join([*record, f"{info.name}/RECORD,,"]) + "\n")
    return target


def _digest(path: Path) -> str:
    """A RECORD file's hash of ``path``: sha256, urlsafe base64 without padding."""
    digest = hashlib.sha256(path.read_bytes()).digest()
    return "sha256=" + base64.urlsafe_b64encode(digest).rstrip(b"=").decode()
