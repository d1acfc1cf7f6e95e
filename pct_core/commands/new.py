"""``pct new NAME``: scaffold a perception plugin distribution for a game that needs Python."""

from __future__ import annotations

import argparse
import re
from importlib import resources
from pathlib import Path
from string import Template

from pct_core.binding.envs import make_env
from pct_core.commands import summary
from pct_core.errors import EnvError, UsageError
from pct_core.paths import check_output_dir, shown_path, write_output
from pct_core.plugins.registry import load_plugins
from pct_core.spec.model import EnvSpec

NAME = re.compile(r"^[a-z][a-z0-9]*$")
MAX_NAME = 64
"""The longest NAME: it becomes directory, package and distribution names."""
FILES = {
    # template -> path in the new distribution
    "pyproject.toml.tmpl": "pyproject.toml",
    "README.md.tmpl": "README.md",
    "plugin.py.tmpl": "pct_{name}/plugin.py",
    "hierarchy.yaml.tmpl": "hierarchies/{name}.yaml",
    "test_plugin.py.tmpl": "tests/test_{name}.py",
}


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("new", help=summary("new"),
                       description="Write a plugin distribution into DIR: pyproject.toml with the "
                       "'pctagent' entry point, pct_NAME/plugin.py (a perceiver skeleton that "
                       "imports only pct_core.api and pct_perception), hierarchies/NAME.yaml and "
                       "tests/test_NAME.py. `pip install -e DIR` registers it. Games that need "
                       "no Python: the built-in 'objects' perception (docs/new-game.md).")
    p.add_argument("name", metavar="NAME", help="plugin name: lower-case letters and digits, "
                   "e.g. kaboom (the perception's and the package's name: pct_NAME)")
    p.add_argument("--env", default="BreakoutNoFrameskip-v4", metavar="ENV_ID",
                   help="the game's environment id (default BreakoutNoFrameskip-v4)")
    p.add_argument("--out", type=Path, metavar="DIR", help="directory to create "
                   "(default: pct-NAME); must not exist or be empty")
    p.set_defaults(handler=main)


def render(name: str, env_id: str, has_fire: bool) -> dict[str, str]:
    """The new distribution's files: relative path -> text."""
    values = {"name": name, "title": name.capitalize(), "env_id": env_id,
              "launch": "" if has_fire else "  launch: {enabled: false}   # the game has no FIRE\n"}
    folder = resources.files("pct_core") / "data" / "new_plugin"
    files = {}
    for template, target in FILES.items():
        text = (folder / template).read_text(encoding="utf-8")
        files[target.format(name=name)] = Template(text).substitute(values)
    files[f"pct_{name}/__init__.py"] = f'"""pctagent perception plugin for {env_id}."""\n'
    return files


def main(args: argparse.Namespace) -> int:
    name = args.name
    if not NAME.match(name) or len(name) > MAX_NAME:
        raise UsageError(f"NAME must be 1-{MAX_NAME} lower-case letters and digits starting "
                         f"with a letter (it becomes the package pct_NAME), got "
                         f"{shown_path(name)!r}")
    owner = load_plugins().provider_owner(name)
    if owner is not None:  # its package would shadow the installed plugin of that name
        raise UsageError(f"NAME {name!r} is taken: perception {name!r} is provided by plugin "
                         f"{owner.name!r} ({owner.distribution}); choose another name")
    out: Path = args.out or Path(f"pct-{name}")
    try:
        taken = out.exists() and (not out.is_dir() or any(out.iterdir()))
    except OSError as exc:  # e.g. a name too long for the file system
        raise UsageError(f"--out {shown_path(out)}: {exc.strerror or exc}") from None
    if taken:
        raise UsageError(f"--out {out} exists and is not an empty directory")
    try:
        env = make_env(EnvSpec(id=args.env))
    except EnvError as exc:
        raise UsageError(str(exc)) from None
    try:
        has_fire = "FIRE" in env.unwrapped.get_action_meanings()
    finally:
        env.close()
    check_output_dir(out)  # made and writable, or one line naming --out
    for relative, text in render(name, args.env, has_fire).items():
        path = out / relative
        path.parent.mkdir(parents=True, exist_ok=True)
        write_output(path, text)
    print(f"wrote {out}: plugin '{name}' for {args.env}")
    print(f"next: pip install -e {out} && pct validate {out / 'hierarchies' / (name + '.yaml')}")
    return 0
