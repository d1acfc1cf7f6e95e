"""The benchmark manifest (``hierarchies/bench.yaml``): which spec plays each game, per protocol.

::

    games:
      Breakout: {paper: breakout.yaml, machado: breakout-v5.yaml}
      Kaboom: {paper: kaboom-objects.yaml}   # no machado spec: skipped under machado, said so
      Skiing: skiing.yaml                    # one spec for both protocols

Paths are relative to the manifest. Every problem is one line
``file:line: key: message (allowed: ...)`` (a :class:`~pct_core.errors.SpecError`),
found before anything is played.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from pct_core.errors import Problem, SpecError, allowed
from pct_core.games import game_name
from pct_core.paths import shown_path
from pct_core.spec.load import read_spec_file

BENCH_PROTOCOLS = ("paper", "machado")
"""The protocols a manifest names specs for (``spec`` plays each spec's own env: no benchmark)."""

DEFAULT_MANIFEST = Path(__file__).resolve().parents[2] / "hierarchies" / "bench.yaml"
"""The manifest beside the shipped hierarchies."""


@dataclass(frozen=True)
class BenchGame:
    """One game of the benchmark and its spec per protocol (absent: not played under it)."""

    game: str
    specs: dict[str, Path]

    def spec_for(self, protocol: str) -> Path | None:
        return self.specs.get(protocol)


@dataclass(frozen=True)
class Manifest:
    file: Path
    games: tuple[BenchGame, ...]


def _check_spec(file: Path, game: str, spec: object, at: tuple,
                problem: Callable[[tuple, str], None]) -> Path | None:
    """The spec path of an entry, resolved against the manifest, or None after a problem."""
    if not isinstance(spec, str) or not spec:
        problem(at, "must be a spec path (relative to the manifest)")
        return None
    resolved = file.parent / spec
    try:
        found = resolved.exists()
        regular = resolved.is_file()
    except OSError as exc:  # a name too long for the file system, a link that loops
        problem(at, f"cannot read the spec file {shown_path(spec)}: "
                f"{exc.strerror or ' '.join(str(exc).split())}")
        return None
    if not regular:
        problem(at, f"no spec file {spec} (looked for {resolved})" if not found else
                f"{spec} is not a regular file (a directory or a device), not a spec file")
        return None
    plays = _game_of_spec(resolved)
    if plays != game:
        problem(at, f"{spec} plays {plays or 'an unknown game'}, not {game}")
        return None
    return resolved


def _game_of_spec(path: Path) -> str | None:
    """The game a spec file's ``env.id`` plays, read from its YAML (None if it cannot be told)."""
    try:
        env = read_spec_file(path).data["env"]
        return game_name(str(env["id"]))
    except (SpecError, TypeError, KeyError):
        return None


def _is_game_name(name: object) -> bool:
    return isinstance(name, str) and name[:1].isupper() and name.isalnum()


def load_manifest(path: str | Path) -> Manifest:
    """Read and check a manifest; raise :class:`SpecError` with every problem, one per line."""
    file = Path(path)
    located = read_spec_file(file)
    data = located.data
    problems: list[Problem] = []

    def problem(where: tuple, message: str) -> None:
        problems.append(located.problem(where, message))

    if not isinstance(data, dict):
        raise SpecError([located.problem((), "a manifest is a mapping with the key games")])
    for key in data:
        if key != "games":
            problem((key,), f"unknown key{allowed(['games'])}")
    games = data.get("games")
    if not isinstance(games, dict) or not games:
        problem(("games",), "must map game names (as in env ids: Breakout, SpaceInvaders) to "
                "a spec path or to {paper: PATH, machado: PATH}")
        raise SpecError(problems)
    found = []
    for game, entry in games.items():
        where = ("games", game)
        if not _is_game_name(game):
            problem(where, "a game name as in env ids (letters and digits, starting with a "
                    "capital: Breakout, SpaceInvaders)")
            continue
        if isinstance(entry, str):
            checked = {"both": (entry, where)}
        elif isinstance(entry, dict) and entry:
            checked = {protocol: (spec, (*where, protocol)) for protocol, spec in entry.items()}
        else:
            problem(where, "must be a spec path or a mapping {paper: PATH, machado: PATH}")
            continue
        specs: dict[str, Path] = {}
        for protocol, (spec, at) in checked.items():
            if protocol != "both" and protocol not in BENCH_PROTOCOLS:
                problem(at, f"unknown protocol{allowed(BENCH_PROTOCOLS)}")
                continue
            resolved = _check_spec(file, game, spec, at, problem)
            if resolved is not None:
                specs.update({p: resolved for p in BENCH_PROTOCOLS} if protocol == "both"
                             else {protocol: resolved})
        found.append(BenchGame(str(game), specs))
    if problems:
        raise SpecError(problems)
    return Manifest(file, tuple(found))
