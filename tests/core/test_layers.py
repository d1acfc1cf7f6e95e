"""The layers of pct_core point down, and no module imports itself back round a circle.

From the bottom: the base (errors, paths, games), the spec format, the control graph, the
plugin API and registry, binding (a spec checked against its plugins and its game,
environments), play, then evaluation and observation, the applications (explore, tune,
bench, the front door), the commands and the command line. An import may go down or stay in
its layer, never up; imports that do not run (under ``if TYPE_CHECKING``) are left out, imports
inside functions are counted. The graph is read from the source (``ast``), so the test
covers every module, imported by the suite or not.
"""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
PACKAGE = ROOT / "pct_core"

LAYERS: list[tuple[str, ...]] = [
    ("pct_core.errors", "pct_core.paths", "pct_core.games", "pct_core.limits"),
    ("pct_core.spec",),
    ("pct_core.control",),
    ("pct_core.api", "pct_core.annotations", "pct_core.hookspecs", "pct_core.perception_api",
     "pct_core.plugins"),
    ("pct_core.binding",),
    ("pct_core.play",),
    ("pct_core.evaluation", "pct_core.observe"),
    ("pct_core.explore", "pct_core.tuning", "pct_core.bench", "pct_core.front",
     "pct_core.reorganisation"),
    ("pct_core.commands",),
    ("pct_core.cli",),
]

MOVED = {"pct_core.spec.check": "pct_core.binding.check",
         "pct_core.play.envs": "pct_core.binding.envs",
         "pct_core.control.agent": "pct_core.play.agent"}
"""Modules moved in 0.3 whose old names are kept for 0.2 code: each only re-exports its new
place (checked below), so it is outside the layers."""


def module_files(*packages: Path) -> dict[str, Path]:
    """Module name -> file of every module in ``packages`` (folders on the import path)."""
    found = {}
    for package in packages:
        for file in package.rglob("*.py"):
            parts = list(file.relative_to(package.parent).with_suffix("").parts)
            if parts[-1] == "__init__":
                parts.pop()
            found[".".join(parts)] = file
    return found


MODULES = module_files(PACKAGE)
OTHERS = module_files(ROOT / "pct_perception",
                      *sorted(p for p in (ROOT / "plugins").iterdir() if (p / "__init__.py").exists()))
"""The perception primitives and the shipped plugins: no layers among them, but no circles."""


def _type_only(parents: list[ast.AST]) -> bool:
    return any(isinstance(p, ast.If) and "TYPE_CHECKING" in ast.unparse(p.test) for p in parents)


def imports_of(module: str, modules: dict[str, Path]) -> set[str]:
    """The ``modules`` that ``module`` imports when it runs (any depth, TYPE_CHECKING left out)."""
    found: set[str] = set()
    stack: list[tuple[ast.AST, list[ast.AST]]] = [(ast.parse(modules[module].read_text()), [])]
    while stack:
        node, parents = stack.pop()
        stack.extend((child, [*parents, node]) for child in ast.iter_child_nodes(node))
        if not isinstance(node, (ast.Import, ast.ImportFrom)) or _type_only(parents):
            continue
        if isinstance(node, ast.Import):
            names = [alias.name for alias in node.names]
        else:
            assert node.level == 0, f"{module}: relative import"
            names = [f"{node.module}.{a.name}" if f"{node.module}.{a.name}" in modules
                     else node.module or "" for a in node.names]
        for name in names:
            while name not in modules and "." in name:
                name = name.rsplit(".", 1)[0]
            if name in modules and name != module:
                found.add(name)
    return found


GRAPH = {m: imports_of(m, MODULES) for m in MODULES}
OTHER_GRAPH = {m: imports_of(m, OTHERS) for m in OTHERS}


def layer_of(module: str) -> int | None:
    """The layer index of a module; None for the package itself (it imports nothing eagerly)
    and the moved names."""
    if module == "pct_core" or module in MOVED:
        return None
    for index, prefixes in enumerate(LAYERS):
        if any(module == p or module.startswith(p + ".") for p in prefixes):
            return index
    raise AssertionError(f"{module} is in no layer: add it to LAYERS")


def test_every_module_has_a_layer():
    for module in MODULES:
        layer_of(module)


def test_no_import_points_up():
    upward = [f"{m} (layer {layer_of(m)}) imports {d} (layer {layer_of(d)})"
              for m, deps in GRAPH.items() for d in deps
              if layer_of(m) is not None and layer_of(d) is not None and layer_of(d) > layer_of(m)]
    assert upward == []


def circles_in(graph: dict[str, set[str]]) -> list[list[str]]:
    """Import circles of ``graph`` (module -> modules it imports), each as a path."""
    state: dict[str, int] = {}
    circles = []

    def visit(start: str) -> None:  # iterative depth-first search, grey/black colouring
        path, iters = [start], [iter(sorted(graph[start]))]
        state[start] = 1
        while path:
            step = next(iters[-1], None)
            if step is None:
                state[path.pop()] = 2
                iters.pop()
            elif state.get(step) == 1:
                circles.append(path[path.index(step):] + [step])
            elif step not in state:
                state[step] = 1
                path.append(step)
                iters.append(iter(sorted(graph[step])))

    for module in sorted(graph):
        if module not in state:
            visit(module)
    return circles


def test_there_is_no_import_circle():
    assert circles_in(GRAPH) == []
    assert circles_in(OTHER_GRAPH) == []


def test_a_moved_name_only_re_exports_its_new_place():
    for old, new in MOVED.items():
        assert GRAPH[old] == {new}, old
        source = MODULES[old].read_text()
        assert f"from {new} import *" in source


@pytest.mark.parametrize("module", ["pct_core.control", "pct_core.control.hierarchy",
                                    "pct_core.spec.load", "pct_core.games"])
def test_the_lower_layers_load_no_emulator_and_no_plugin_machinery(module):
    code = (f"import sys, {module}\n"
            "print(sorted(m for m in ('gymnasium', 'ale_py', 'pluggy', 'cv2') if m in sys.modules))")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          cwd=ROOT, check=True)
    assert done.stdout.strip() == "[]"
