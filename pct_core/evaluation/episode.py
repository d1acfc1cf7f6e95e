"""Playing one evaluation episode in a worker and turning it into a results row.

Workers of every backend (in-process, local processes, Ray tasks) run
:func:`play_episode`. Each episode gets a fresh agent, and the environment is
reset with the episode's seed, so an episode's result depends only on the plan
and the seed: never on which worker played it or what it played before. That
is what lets ``pct run --seed S+i`` replay episode i alone.
"""

from __future__ import annotations

import os
import socket
import sys
import time
from importlib import metadata
from typing import Any

from pct_core.control.agent import Agent
from pct_core.errors import EnvError
from pct_core.evaluation.plan import EvalPlan, check_plan
from pct_core.play.envs import make_env
from pct_core.play.runner import ERROR, run_episode
from pct_core.plugins.registry import PluginRegistry, load_plugins
from pct_core.spec.check import CheckedSpec

_DISTRIBUTIONS = ("pctagent", "ale-py", "gymnasium", "numpy")


def one_line(exc: BaseException) -> str:
    """``Type: message`` on one line; the runner's own errors already say what failed."""
    text = " ".join(str(exc).split())
    if isinstance(exc, EnvError) and text:
        return text
    return f"{type(exc).__name__}: {text}" if text else type(exc).__name__


def _version(dist: str) -> str:
    try:
        return metadata.version(dist)
    except metadata.PackageNotFoundError:
        return "?"


def versions_of(checked: CheckedSpec, registry: PluginRegistry) -> str:
    """``dist=version ...`` of pctagent, the emulator stack and the spec's perception plugin."""
    names = {d: _version(d) for d in _DISTRIBUTIONS}
    owner = registry.provider_owner(checked.provider.name)
    if owner is not None and owner.distribution not in names:
        names[owner.distribution] = owner.version
    return " ".join(f"{d}={v}" for d, v in names.items())


class EpisodePlayer:
    """A worker's state for one plan: the checked spec and one environment, made once.

    ``prepared`` (a checked spec and its versions string) skips re-checking the
    spec when the worker shares the parent's memory (in-process or forked).
    """

    def __init__(self, plan: EvalPlan,
                 prepared: tuple[CheckedSpec, str] | None = None) -> None:
        self.plan = plan
        self.checked, self.versions = prepared if prepared is not None else (None, "")
        self.env = None
        self.worker = f"{socket.gethostname()}:{os.getpid()}"

    def _setup(self) -> None:
        registry = load_plugins()
        self.checked = check_plan(self.plan, registry)
        self.versions = versions_of(self.checked, registry)

    def play(self, index: int, seed: int) -> dict[str, Any]:
        """Play episode ``index`` with ``seed``; never raises for an episode's own failure."""
        start = time.perf_counter()
        try:
            if self.checked is None:
                self._setup()
            if self.env is None:
                self.env = make_env(self.checked.spec.env)
            result = run_episode(self.env, Agent(self.checked), seed,
                                 noop_max=self.plan.noop_max, max_frames=self.plan.max_frames)
        except Exception as exc:  # the episode's failure is recorded, the worker goes on
            self.close()
            return error_row(self.plan, index, seed, one_line(exc), versions=self.versions,
                             worker=self.worker, wall_seconds=time.perf_counter() - start,
                             peak_rss=peak_rss_mb())
        return {"episode": index, "seed": seed, "status": "ok", "score": result.score,
                "noops": result.noops, "frames": result.frames, "steps": result.steps,
                "lives_lost": result.lives_lost, "terminated": result.terminated,
                "truncated": result.truncated, "wall_seconds": round(result.wall_seconds, 4),
                "error": "", "spec_hash": self.plan.spec_hash, "versions": self.versions,
                "worker": self.worker, "peak_rss_mb": peak_rss_mb(),
                "end_reason": result.end_reason}

    def close(self) -> None:
        if self.env is not None:
            try:
                self.env.close()
            except Exception:
                pass
            self.env = None


def error_row(plan: EvalPlan, index: int, seed: int, message: str, *, versions: str = "",
              worker: str = "", wall_seconds: float = 0.0,
              peak_rss: float | str = "") -> dict[str, Any]:
    """The row recorded for an episode that did not finish."""
    return {"episode": index, "seed": seed, "status": "error", "score": "", "noops": "",
            "frames": "", "steps": "", "lives_lost": "", "terminated": "", "truncated": "",
            "wall_seconds": round(wall_seconds, 4), "error": message,
            "spec_hash": plan.spec_hash, "versions": versions, "worker": worker,
            "peak_rss_mb": peak_rss, "end_reason": ERROR}


def peak_rss_mb() -> float | str:
    """This process's peak resident set size so far, in MB (empty where unknown)."""
    try:
        import resource
    except ImportError:  # not on this platform
        return ""
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    return round(peak / (1024 * 1024 if sys.platform == "darwin" else 1024), 1)


_PLAYERS: dict[str, EpisodePlayer] = {}


def play_cached(plan: EvalPlan, index: int, seed: int) -> dict[str, Any]:
    """:meth:`EpisodePlayer.play` with one player per plan and process (for Ray tasks)."""
    player = _PLAYERS.get(plan.spec_hash)
    if player is None or player.plan != plan:
        player = _PLAYERS[plan.spec_hash] = EpisodePlayer(plan)
    return player.play(index, seed)
