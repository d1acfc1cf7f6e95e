"""Time limits of play: a hung perceiver ends its episode as ``timeout`` and the run goes on.

The watchdog's rule is tested in this process with a counter standing in for
the emulator's frames; the commands are tested on the real emulator with the
test plugin of :mod:`eval_support` hanging one episode: in Python (``hang``,
the watchdog inside the worker stops it) and deaf to the watchdog (``deaf``, as
native code that never returns: the parent kills the worker).
"""

from __future__ import annotations

import threading
import time

import pytest
from eval_support import crashy_spec, pct_eval, rows
from support import pct_inprocess

from pct_core.commands.options import seconds_option
from pct_core.limits import EpisodeTimeout, TimeLimits, Watchdog

pytestmark = pytest.mark.slow(seconds=16)


def test_a_step_without_progress_raises_after_the_step_limit():
    start = time.monotonic()
    with pytest.raises(EpisodeTimeout, match="a step took longer than its time limit of 0.2 s"):
        with Watchdog(TimeLimits(0.2, None), lambda: 7):
            time.sleep(5)
    assert 0.2 <= time.monotonic() - start < 2


def test_progress_keeps_a_long_episode_alive_until_the_episode_limit():
    frames = iter(range(10**9))
    beats: list[float] = []
    start = time.monotonic()
    with pytest.raises(EpisodeTimeout, match="the episode took longer"):
        with Watchdog(TimeLimits(0.2, 0.8), lambda: next(frames), beats.append):
            while True:  # an episode whose frames move: no step limit, only the episode's
                time.sleep(0.01)
    assert 0.8 <= time.monotonic() - start < 3
    assert len(beats) >= 3  # each tick that saw progress told the heartbeat


def test_a_plugin_catching_exception_cannot_swallow_the_timeout():
    with pytest.raises(EpisodeTimeout):
        with Watchdog(TimeLimits(0.1, None), lambda: 0):
            try:
                time.sleep(5)
            except Exception:
                pass


def test_no_limits_and_other_threads_leave_the_timer_alone():
    with Watchdog(TimeLimits(None, None), lambda: 0) as dog:
        time.sleep(0.1)
    assert not dog.active
    seen = []
    thread = threading.Thread(target=lambda: seen.append(Watchdog(TimeLimits(), lambda: 0).active))
    thread.start()
    thread.join()
    assert seen == [False]


@pytest.mark.parametrize("text", ["-1", "nan", "inf", "soon", "1e12"])
def test_a_bad_limit_is_refused_naming_the_value(text):
    import argparse
    with pytest.raises(argparse.ArgumentTypeError, match=repr(text)):
        seconds_option("--step-timeout")(text)
    assert seconds_option("--step-timeout")("0") is None


@pytest.mark.parametrize("mode,backend", [("hang", "process"), ("deaf", "process"),
                                          ("hang", "serial")])
def test_a_hung_episode_ends_as_timeout_and_the_others_play(crashy_site, tmp_path, mode,
                                                            backend):
    spec, _ = crashy_spec(tmp_path, mode)
    out = tmp_path / "results"
    workers = ("--workers", "2") if backend == "process" else ("--backend", "serial")
    start = time.monotonic()
    result = pct_eval(spec, out, *workers, "--step-timeout", "3", episodes=4,
                      env={"PYTHONPATH": str(crashy_site)}, timeout=90)
    assert time.monotonic() - start < 60
    assert result.returncode == 1, result.stderr
    assert "Traceback" not in result.stderr
    recorded = rows(out)
    assert sorted(int(r["episode"]) for r in recorded) == [0, 1, 2, 3]
    timed_out = [r for r in recorded if r["end_reason"] == "timeout"]
    assert len(timed_out) == 1 and timed_out[0]["status"] == "error"
    assert "time limit of 3 s" in timed_out[0]["error"]
    if mode == "deaf":
        assert timed_out[0]["error"].startswith("worker stopped responding")
    assert sum(r["status"] == "ok" for r in recorded) == 3
    assert "1 episode(s) failed" in result.stderr


def test_pct_run_stops_a_hung_episode_with_one_line(crashy_site, tmp_path):
    spec, _ = crashy_spec(tmp_path, "hang")
    # (3 s, as above: with 1 s the reset and first step of a loaded machine ran into the limit)
    result = pct_inprocess("run", str(spec), "--episodes", "1", "--step-timeout", "3",
                           env={"PYTHONPATH": str(crashy_site)}, timeout=60)
    assert result.returncode == 1
    assert "Traceback" not in result.stderr
    assert "stopped in step 31: a step took longer than its time limit of 3 s" in result.stderr
