"""Fixtures shared by all tests (helpers to import are in support.py)."""

from __future__ import annotations

import os
import secrets
import shutil
import signal
import sys
import tempfile
from pathlib import Path

import pytest

# Bytecode caches, as Python writes them by default (``__pycache__``, ignored by git), also
# where PYTHONDONTWRITEBYTECODE is set (this project's development machines set it): the suite
# starts about a hundred Python processes that import pctagent (`pct` subprocesses, Ray
# workers, spawned workers), and without caches each compiled its sources again (about 0.2
# CPU-seconds a process) and each test worker rewrote every test module's asserts again. Set
# here, before the test workers start, so that they and every process they start inherit it.
os.environ.pop("PYTHONDONTWRITEBYTECODE", None)
sys.dont_write_bytecode = False


def _ray_token() -> Path | None:
    """One Ray authentication token for the whole suite, in a file of its own (the path is
    set in ``RAY_AUTH_TOKEN_PATH`` before the test workers start, so every Ray the suite starts
    or joins, and every driver, reads it): Ray 2.59 and later start a cluster only with a
    token, and a Ray that finds none writes one into the user's ~/.ray. A process caches the
    token it read first, so a test that set one of its own would break the next Ray the same
    test process starts. None where the user set a token already. (Older Rays ignore it.)"""
    if os.environ.get("RAY_AUTH_TOKEN") or os.environ.get("RAY_AUTH_TOKEN_PATH"):
        return None
    token = Path(tempfile.mkdtemp(prefix="pctagent-tests-ray-")) / "auth_token"
    token.touch(mode=0o600)
    token.write_text(secrets.token_hex(32), encoding="ascii")
    os.environ["RAY_AUTH_TOKEN_PATH"] = str(token)
    return token


_RAY_TOKEN = _ray_token()


def pytest_configure(config):
    """SIGINT as an interactive shell leaves it, for the `pct` processes the tests interrupt.

    A shell starts a background job (``pytest &``, a CI step) with SIGINT ignored, its children
    inherit that, and a Python started with SIGINT ignored never raises KeyboardInterrupt: a
    test sending SIGINT to a `pct` it started then saw the run finish with exit 0."""
    if signal.getsignal(signal.SIGINT) is signal.SIG_IGN:
        signal.signal(signal.SIGINT, signal.default_int_handler)


def pytest_unconfigure(config):
    """The suite's Ray token goes with the process that made it."""
    if _RAY_TOKEN is not None:
        shutil.rmtree(_RAY_TOKEN.parent, ignore_errors=True)


def pytest_xdist_auto_num_workers(config):
    """``-n auto``: one worker more than the cores. A module that waits (a Ray start, a time
    limit, a process being killed) leaves its core idle, and the extra worker fills it: on this
    project's 2-core machine the suite took 257 s with 2 workers, 214 s with 3 and 242 s with
    4. ``PYTEST_XDIST_AUTO_NUM_WORKERS`` still decides when it is set."""
    if os.environ.get("PYTEST_XDIST_AUTO_NUM_WORKERS"):
        return None  # xdist's own reading of it
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
    return (cores or 1) + 1


def pytest_collection_modifyitems(config, items):
    """The modules marked ``slow(seconds=N)`` first, the slowest first; the others after them in
    their own order. A module's tests stay together (``--dist loadfile``), so handing out the
    long modules first lets the workers end together instead of one playing a long module
    while the other has finished."""
    def seconds(item) -> float:
        marker = item.get_closest_marker("slow")
        return float(marker.kwargs.get("seconds", 0)) if marker else 0.0

    items.sort(key=lambda item: -seconds(item))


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


@pytest.fixture(scope="session", autouse=True)
def pooled_environments():
    """One pool of idle environments for the test process, as every `pct` command has its own:
    a test that makes an environment of a game another test closed reuses it instead of
    loading the ROM again (0.2 s). A reused environment plays exactly as a new one
    (tests/core/test_seeded_reset.py)."""
    from pct_core.binding.env_pool import pooled_envs

    with pooled_envs() as pool:
        yield pool
