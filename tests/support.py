"""Helpers every test module may import: the repository's paths and `pct`, run in this process
or as a subprocess.

(They live here, not in conftest.py: a test directory with its own conftest.py would
shadow a ``from support import ...``.)
"""

from __future__ import annotations

import contextlib
import faulthandler
import importlib
import importlib.util
import io
import logging
import os
import signal
import subprocess
import sys
import traceback
import types
from collections.abc import Iterator
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
HIERARCHIES = ROOT / "hierarchies"


def load_script(path: Path, name: str) -> types.ModuleType:
    """A Python file that is not in a package (a benchmark script, a shared test helper) as a
    module, registered in ``sys.modules`` under ``name`` as an import would (a dataclass looks
    its module up there)."""
    spec = importlib.util.spec_from_file_location(name, path)
    assert spec is not None and spec.loader is not None, path
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    spec.loader.exec_module(module)
    return module


def pct_command() -> list[str]:
    """The installed `pct` console script of this interpreter's environment."""
    script = Path(sys.executable).with_name("pct")
    return [str(script)] if script.exists() else [sys.executable, "-m", "pct_core.cli"]


def run_pct(*args: str, env: dict[str, str] | None = None, cwd: Path | None = None,
            timeout: float = 120) -> subprocess.CompletedProcess[str]:
    """Run `pct ARGS...` as a real subprocess and capture its output.

    For the tests where the process is the point: signals, a closed or piped standard
    stream, a module shadowed on PYTHONPATH, a memory blow-up, a Ray driver whose workers need
    PYTHONPATH, what native code prints on stderr, the console script itself. Every other test
    runs `pct` with :func:`pct_inprocess` (0.5-1 s of imports quicker each time).
    """
    full_env = {**os.environ, **(env or {})}
    return subprocess.run([*pct_command(), *args], capture_output=True, text=True,
                          env=full_env, cwd=cwd or ROOT, timeout=timeout)


_SIGNALS = (signal.SIGALRM, signal.SIGTERM, signal.SIGINT, signal.SIGPIPE)


def _process_state() -> tuple[object, ...]:
    """What a command run in this process must leave as it found it: the signal handlers, the
    interval timer (a watchdog's SIGALRM left armed would interrupt a later test) and the root
    logger's handlers."""
    return ([signal.getsignal(s) for s in _SIGNALS], signal.getitimer(signal.ITIMER_REAL)[0] > 0,
            list(logging.getLogger().handlers))


@contextlib.contextmanager
def _environment(args: tuple[str, ...], env: dict[str, str] | None,
                 cwd: Path) -> Iterator[None]:
    """While the block runs: ``env`` added to os.environ, ``cwd`` entered, ``sys.argv`` what the
    console script would see, and ``env``'s PYTHONPATH in front of sys.path as a new process
    would have it. Afterwards all is put back, and the modules imported from those PYTHONPATH
    directories are forgotten, so that the next run imports them afresh as a new process does."""
    saved, where, argv, path = dict(os.environ), os.getcwd(), sys.argv, list(sys.path)
    extra = [entry for entry in (env or {}).get("PYTHONPATH", "").split(os.pathsep)
             if entry and entry not in sys.path]  # (those on sys.path already are here)
    _refuse_shadowing(extra)
    os.environ.update(env or {})
    os.chdir(cwd)
    sys.argv = [str(Path(sys.executable).with_name("pct")), *args]
    sys.path[:0] = extra
    importlib.invalidate_caches()
    try:
        yield
    finally:
        sys.path[:] = path
        for name in [name for name, module in sys.modules.items() if _under(module, extra)]:
            del sys.modules[name]
        importlib.invalidate_caches()
        sys.argv = argv
        os.chdir(where)
        os.environ.clear()
        os.environ.update(saved)


def _under(module: object, directories: list[str]) -> bool:
    """Whether ``module`` was loaded from a file in one of ``directories``."""
    file = getattr(module, "__file__", None)
    return bool(file and directories) and any(
        Path(file).resolve().is_relative_to(Path(d).resolve()) for d in directories)


def _refuse_shadowing(directories: list[str]) -> None:
    """A PYTHONPATH directory holding a module this process has already imported (a fake
    ``matplotlib`` that hides the real one) would not shadow it here: such tests use run_pct."""
    for directory in map(Path, directories):
        names = {p.stem if p.suffix == ".py" else p.name for p in directory.glob("*")
                 if p.suffix == ".py" or (p / "__init__.py").exists()}
        taken = sorted(names & set(sys.modules))
        if taken:
            raise ValueError(f"{directory} shadows {', '.join(taken)}, already imported in "
                             "this process; run this test's pct with run_pct")


def _text(stream: io.TextIOWrapper) -> str:
    """What was written to ``stream``, decoded as ``subprocess.run(text=True)`` decodes a pipe
    (universal newlines: a progress bar's carriage return reads as a line end)."""
    stream.flush()
    data = stream.buffer.getvalue()  # type: ignore[attr-defined]
    return io.TextIOWrapper(io.BytesIO(data), encoding="utf-8", newline=None).read()


def pct_inprocess(*args: str, env: dict[str, str] | None = None, cwd: Path | None = None,
                  timeout: float = 120) -> subprocess.CompletedProcess[str]:
    """Run `pct ARGS...` in this process, as :func:`run_pct` runs it in a new one.

    ``pct_core.cli.main`` is called with standard output and error captured (text streams over
    bytes, like pipes); its return value or ``SystemExit`` code is the return code, and an
    exception it lets through is printed as Python would print it, with return code 1. The
    environment and working directory are put back afterwards, and the run must leave the
    signal handlers and the interval timer as it found them (else the test fails: a leak would
    change later tests). A run still going after ``timeout`` seconds ends the test process with
    a traceback of every thread, as a hung subprocess would fail its test.

    A plugin installed in a directory on ``env``'s PYTHONPATH is found through its entry
    points, as a new process finds it (see :func:`_environment`); a directory meant to hide a
    module already imported here is refused (those tests use run_pct).
    """
    from pct_core.cli import main

    out = io.TextIOWrapper(io.BytesIO(), encoding="utf-8", write_through=True)
    err = io.TextIOWrapper(io.BytesIO(), encoding="utf-8", write_through=True)
    before = _process_state()
    with _environment(args, env, cwd or ROOT):
        faulthandler.dump_traceback_later(timeout, exit=True)
        try:
            with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
                try:
                    code = main(list(args))
                except SystemExit as exc:
                    code = _exit_code(exc.code, err)
                except Exception:  # what the interpreter would print before exiting with 1
                    traceback.print_exc(file=err)
                    code = 1
        finally:
            faulthandler.cancel_dump_traceback_later()
    after = _process_state()
    assert after == before, f"pct {' '.join(args)} left the process changed: {before} -> {after}"
    return subprocess.CompletedProcess(["pct", *args], int(code or 0), _text(out), _text(err))


def _exit_code(code: object, err: io.TextIOWrapper) -> int:
    """The exit status of ``sys.exit(code)``: a message is printed on stderr, status 1."""
    if code is None or isinstance(code, int):
        return int(code or 0)
    print(code, file=err)
    return 1


ALE_BANNER = ("A.L.E: Arcade Learning Environment", "[Powered by Stella]")
"""The start of the lines ale-py itself may print on stderr (not pctagent's)."""


def one_line_error(result: subprocess.CompletedProcess[str], code: int = 2) -> str:
    """The single line ``pct`` printed on stderr for an error with exit ``code``."""
    assert result.returncode == code, (result.returncode, result.stdout, result.stderr)
    lines = [line for line in result.stderr.splitlines()
             if line.strip() and not line.startswith(ALE_BANNER)]
    assert len(lines) == 1, result.stderr
    assert "Traceback" not in result.stderr
    return lines[0]


class RamPlayer:
    """A scripted player for the emulator tests: it decides from the RAM (which only tests may
    read), through :meth:`choose`; it has the ``reset``/``act`` of an agent, so the episode loop
    plays it like one."""

    def __init__(self, env) -> None:
        self.ale = env.unwrapped.ale
        self.step = 0

    def reset(self, frame, seed=None) -> None:
        self.step = 0

    def act(self, frame) -> int:
        self.step += 1
        return self.choose(self.ale.getRAM())

    def choose(self, ram) -> int:
        raise NotImplementedError


def hook_plugin(hook: str, item: object) -> object:
    """A plugin object whose one hook ``hook`` registers ``item`` (for the registry's checks of
    what a plugin registers, without installing a distribution)."""
    from pct_core.api import hookimpl

    class Plugin:
        pass

    def register_all(register):
        register(item)

    register_all.__name__ = hook
    setattr(Plugin, hook, staticmethod(hookimpl(register_all)))
    return Plugin()
