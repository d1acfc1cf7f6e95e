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
from collections.abc import Callable
from importlib import metadata
from typing import Any

from pct_core.binding.check import CheckedSpec
from pct_core.binding.envs import make_env
from pct_core.errors import EnvError, EpisodeTimeoutError
from pct_core.evaluation.agents import agent_kind
from pct_core.evaluation.plan import EvalPlan
from pct_core.limits import DEFAULT_LIMITS, TIMEOUT, TimeLimits, within_step_limit
from pct_core.play.runner import ERROR, run_episode
from pct_core.plugins.registry import PluginRegistry, load_plugins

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


def base_versions() -> str:
    """``dist=version ...`` of pctagent and the emulator stack."""
    return " ".join(f"{d}={_version(d)}" for d in _DISTRIBUTIONS)


def versions_of(checked: CheckedSpec | None, registry: PluginRegistry) -> str:
    """``dist=version ...`` of pctagent, the emulator stack and the spec's perception plugin.

    ``checked`` is None for an agent without a spec (the random agent).
    """
    names = {d: _version(d) for d in _DISTRIBUTIONS}
    owner = registry.provider_owner(checked.provider.name) if checked is not None else None
    if owner is not None and owner.distribution not in names:
        names[owner.distribution] = owner.version
    return " ".join(f"{d}={v}" for d, v in names.items())


def prepare(plan: EvalPlan, registry: PluginRegistry) -> tuple[Any, str]:
    """What a worker of ``plan`` needs made once (see :class:`EpisodePlayer`), made here."""
    made = agent_kind(plan.agent).prepare(plan, registry)
    return made, versions_of(made if isinstance(made, CheckedSpec) else None, registry)


class EpisodePlayer:
    """A worker's state for one plan: what its agent kind prepares, and one environment, made once.

    ``prepared`` (that and its versions string: for a hierarchy, its checked
    spec) skips preparing again when the worker shares the parent's memory
    (in-process or forked). What picks the actions comes from the plan's
    agent kind (:mod:`pct_core.evaluation.agents`); the episode loop is the same
    for every kind. An episode that passes a time limit (``limits``) ends as an
    error row with end reason ``timeout``, and ``timed_out`` says the worker
    should be replaced (a hung plugin may have left threads or locks behind).
    """

    def __init__(self, plan: EvalPlan, prepared: tuple[Any, str] | None = None,
                 limits: TimeLimits = DEFAULT_LIMITS,
                 heartbeat: Callable[[float], None] | None = None) -> None:
        self.plan = plan
        self.limits, self.heartbeat = limits, heartbeat
        self.timed_out = False
        self.kind = agent_kind(plan.agent)
        self.ready = prepared is not None
        self.checked, self.versions = prepared if prepared is not None else (None, "")
        self.env = None
        self.failed: BaseException | None = None
        self.worker = f"{socket.gethostname()}:{os.getpid()}"

    def warm(self) -> None:
        """Make the plan's spec, plugins and environment now (under the step limit), so that
        the next :meth:`play` measures the episode alone: a Ray task reports its start after
        this, and its episode limit counts from then. A failure is not raised here: the next
        :meth:`play` records it as that episode's row."""
        try:
            within_step_limit(self.limits, "setting up the worker", self._environment,
                              self.heartbeat)
        except Exception as exc:
            self.failed = exc

    def _setup(self) -> None:
        self.checked, self.versions = prepare(self.plan, load_plugins())
        self.ready = True

    def play(self, index: int, seed: int) -> dict[str, Any]:
        """Play episode ``index`` with ``seed``; never raises for an episode's own failure."""
        start = time.perf_counter()
        try:
            if self.failed is not None:
                failed, self.failed = self.failed, None
                raise failed
            agent = within_step_limit(self.limits, "building the agent", self._agent,
                                      self.heartbeat)
            result = run_episode(self.env, agent, seed,
                                 noop_max=self.plan.noop_max, max_frames=self.plan.max_frames,
                                 limits=self.limits, heartbeat=self.heartbeat)
        except Exception as exc:  # the episode's failure is recorded, the worker goes on
            self.close()
            self.timed_out = isinstance(exc, EpisodeTimeoutError)
            return error_row(self.plan, index, seed, one_line(exc), versions=self.versions,
                             worker=self.worker, wall_seconds=time.perf_counter() - start,
                             peak_rss=peak_rss_mb(),
                             end_reason=TIMEOUT if self.timed_out else ERROR)
        return {"episode": index, "seed": seed, "status": "ok", "score": result.score,
                "noops": result.noops, "frames": result.frames, "steps": result.steps,
                "lives_lost": result.lives_lost, "terminated": result.terminated,
                "truncated": result.truncated, "wall_seconds": round(result.wall_seconds, 4),
                "error": "", "spec_hash": self.plan.spec_hash, "versions": self.versions,
                "worker": self.worker, "peak_rss_mb": peak_rss_mb(),
                "end_reason": result.end_reason}

    def _environment(self) -> None:
        """The plan's spec and environment, made once."""
        if not self.ready:
            self._setup()
        if self.env is None:
            self.env = make_env(self.kind.env_spec(self.checked, self.plan))

    def _agent(self) -> Any:
        """The plan's spec and environment (made once) and a fresh agent for an episode."""
        self._environment()
        return self.kind.build(self.checked, self.env)

    def close(self) -> None:
        if self.env is not None:
            try:
                self.env.close()
            except Exception:
                pass
            self.env = None


def error_row(plan: EvalPlan, index: int, seed: int, message: str, *, versions: str = "",
              worker: str = "", wall_seconds: float = 0.0,
              peak_rss: float | str = "", end_reason: str = ERROR) -> dict[str, Any]:
    """The row recorded for an episode that did not finish (``error`` or ``timeout``)."""
    return {"episode": index, "seed": seed, "status": "error", "score": "", "noops": "",
            "frames": "", "steps": "", "lives_lost": "", "terminated": "", "truncated": "",
            "wall_seconds": round(wall_seconds, 4), "error": message,
            "spec_hash": plan.spec_hash, "versions": versions, "worker": worker,
            "peak_rss_mb": peak_rss, "end_reason": end_reason}


def peak_rss_mb() -> float | str:
    """This process's peak resident set size so far, in MB (empty where unknown)."""
    try:
        import resource
    except ImportError:  # not on this platform
        return ""
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    return round(peak / (1024 * 1024 if sys.platform == "darwin" else 1024), 1)


_PLAYERS: dict[str, EpisodePlayer] = {}


def cached_player(plan: EvalPlan, limits: TimeLimits = DEFAULT_LIMITS) -> EpisodePlayer:
    """This process's player of ``plan`` (for Ray tasks: a worker plays many episodes)."""
    player = _PLAYERS.get(plan.spec_hash)
    if player is None or player.plan != plan or player.limits != limits:
        player = _PLAYERS[plan.spec_hash] = EpisodePlayer(plan, limits=limits)
    return player


def play_cached(plan: EvalPlan, index: int, seed: int,
                limits: TimeLimits = DEFAULT_LIMITS) -> dict[str, Any]:
    """:meth:`EpisodePlayer.play` with one player per plan and process (for Ray tasks).

    A player whose episode timed out is dropped: the next task makes a new one.
    """
    player = cached_player(plan, limits)
    row = player.play(index, seed)
    if player.timed_out:
        player.close()
        del _PLAYERS[plan.spec_hash]
    return row
