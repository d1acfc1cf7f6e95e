"""Games: which game an env id plays, per-game facts (``games.yaml``) and published scores
(``published.yaml``), the package's data files.

The one place an environment id is read as a game (:func:`game_name`, :func:`game_of`); it
needs no emulator, so every layer can use it.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from functools import lru_cache
from importlib import resources
from typing import Any

import yaml

from pct_core.errors import UsageError


def _read(name: str) -> Any:
    text = resources.files("pct_core").joinpath("data", name).read_text(encoding="utf-8")
    # libyaml's loader when PyYAML has it: published.yaml is long, and the pure-Python one slow.
    return yaml.load(text, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))


@dataclass(frozen=True)
class GameFacts:
    """What the evaluation needs to know about a game."""

    name: str
    max_score: float | None = None
    """The highest score the game allows (a "perfect game"); None when unknown."""
    min_score: float | None = None
    max_step_reward: float | None = None
    """The largest |reward| one step can give in real play; more means the emulator froze."""
    freeze_frame: int | None = None
    """The episode frame at which the game stops being playable (an emulator freeze)."""


@lru_cache(maxsize=None)
def _games() -> dict[str, GameFacts]:
    data = _read("games.yaml")["games"]
    return {name: GameFacts(name, facts.get("max_score"), facts.get("min_score"),
                            facts.get("max_step_reward"), facts.get("freeze_frame"))
            for name, facts in data.items()}


def game_facts(game: str) -> GameFacts:
    """Facts about ``game`` (an empty record for a game the data file does not know)."""
    return _games().get(game, GameFacts(game))


_ENV_ID = re.compile(r"^(?:ALE/)?(?P<game>[A-Z][A-Za-z0-9]*?)(?:NoFrameskip|Deterministic)?"
                     r"-v(?P<version>\d+)$")


def game_name(env_id: str) -> str | None:
    """The game an env id plays (``ALE/Pong-v5``, ``PongNoFrameskip-v4`` -> ``Pong``), or None."""
    match = _ENV_ID.match(env_id)
    return match.group("game") if match else None


def game_of(env_id: str) -> str:
    """The game an env id plays: ``ALE/Breakout-v5`` and ``BreakoutNoFrameskip-v4`` -> ``Breakout``;
    a one-line UsageError for an id that names no game this way."""
    game = game_name(env_id)
    if game is None:
        raise UsageError(f"cannot tell the game from env id {env_id!r} (expected ALE/<Game>-v5 or "
                         "<Game>NoFrameskip-v4); use --protocol spec")
    return game


def file_stem(env_id: str) -> str:
    """A file-name stem for an env id's game: ``ALE/Kaboom-v5`` -> ``kaboom``; an id that names
    no game this way gives its last part, lower case, in file-name characters."""
    base = game_name(env_id) or env_id.split("/")[-1]
    return re.sub(r"[^a-z0-9]+", "-", base.lower()).strip("-") or "game"


@dataclass(frozen=True)
class PublishedScore:
    """One published agent's figures for one game."""

    agent: str
    game: str
    protocol: str
    training_frames: str
    training_frames_approx: bool
    source: str
    """The citation, one line."""
    url: str | None
    mean: float | None = None
    median: float | None = None
    max: float | None = None
    approx: frozenset[str] = field(default_factory=frozenset)
    """Which of mean/median/max are approximate (as commonly tabulated)."""
    note: str = ""
    protocol_id: str = "none"
    """Which protocol family the figure was measured under: ``noop_starts``,
    ``sticky_actions``, ``pct_paper`` or ``none`` (see published.yaml)."""
    mean_range: tuple[float, float] | None = None
    """(low, high) where the source gives several means (variants of one agent), no single one."""


@lru_cache(maxsize=None)
def published_scores() -> tuple[PublishedScore, ...]:
    """Every published figure in the data file, in file order."""
    data = _read("published.yaml")
    sources = data["sources"]
    rows = []
    for agent in data["agents"]:
        source = sources[agent["source"]]
        for game, figures in agent["scores"].items():
            approx = figures.get("approx", False)
            if approx is True:
                approx = ["mean", "median", "max"]
            rows.append(PublishedScore(
                agent=agent["name"], game=game, protocol=agent["protocol"],
                training_frames=str(agent["training_frames"]),
                training_frames_approx=bool(agent.get("training_frames_approx", False)),
                source=source["cite"], url=source.get("url"),
                mean=figures.get("mean"), median=figures.get("median"), max=figures.get("max"),
                approx=frozenset(approx or ()), note=figures.get("note", ""),
                protocol_id=agent.get("protocol_id", "none"),
                mean_range=tuple(figures["mean_range"]) if "mean_range" in figures else None))
    return tuple(rows)


def published_for(game: str) -> list[PublishedScore]:
    return [p for p in published_scores() if p.game == game]


@lru_cache(maxsize=None)
def atari57_games() -> tuple[str, ...]:
    """The 57 games of the Atari-57 benchmark, as named in env ids (``MontezumaRevenge``)."""
    return tuple(_read("published.yaml")["atari57"])


def published_figure(game: str, agent: str) -> PublishedScore | None:
    """The published row of ``agent`` for ``game``, or None."""
    return next((p for p in published_for(game) if p.agent == agent), None)
