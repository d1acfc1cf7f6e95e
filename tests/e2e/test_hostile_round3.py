"""Failures found by the hostile audit of issue 25 (round 3): one small test per failure.

Each test failed on the audited main (372b398) and passes since its fix (`pct report`'s
incomplete and empty runs are tested in tests/eval/test_report.py). They drive
the real `pct` on short real ALE episodes: in this process (a command that would hang runs
into the time limit of `pct_inprocess`, which ends the test process), as a subprocess where a
process-wide state is at stake (a closed standard output), the parser alone where that is
enough.
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from distributions import install_made, make_distribution
from support import HIERARCHIES, one_line_error, pct_inprocess, run_pct

from pct_core.cli import build_parser

pytestmark = pytest.mark.slow(seconds=30)

PONG = HIERARCHIES / "pong.yaml"

HANG_GUARD = 60
"""Seconds a command that must answer at once is given before it counts as hung."""


# --- a results count no run can reach: the plan of 1e11 episodes eats gigabytes -------------

@pytest.mark.parametrize("command", [
    ["eval", str(PONG), "--protocol", "spec", "--episodes", "99999999999"],
    ["tune", str(PONG), "--protocol", "spec", "--episodes", "99999999999"],
    ["bench", "--protocol", "paper", "--episodes", "99999999999"],
])
def test_a_huge_episode_count_is_refused_like_pct_run_does(command: list[str]) -> None:
    """`pct run --episodes` stops at 100000; eval/tune/bench took 99999999999 and grew to
    3.4 GB resident in 25 s without playing one episode."""
    with pytest.raises(SystemExit) as stop:
        build_parser().parse_args(command)
    assert stop.value.code == 2


# --- a FIFO as an input file: read without end ------------------------------------------------

def test_validate_of_a_fifo_is_one_line_not_a_hang(tmp_path: Path) -> None:
    """`pct validate FIFO` (also run, trace, bench --manifest) blocked for ever on the open."""
    fifo = tmp_path / "spec.yaml"
    os.mkfifo(fifo)
    result = pct_inprocess("validate", str(fifo), timeout=HANG_GUARD)
    assert result.returncode == 2, result.stderr
    assert str(fifo) in result.stderr and "Traceback" not in result.stderr


def test_plot_of_a_fifo_is_one_line_not_a_hang(tmp_path: Path) -> None:
    fifo = tmp_path / "trace.csv"
    os.mkfifo(fifo)
    result = pct_inprocess("plot", str(fifo), "--out", str(tmp_path / "t.png"), timeout=HANG_GUARD)
    assert str(fifo) in one_line_error(result)


# --- record: a scale no canvas can have -------------------------------------------------------

def test_record_with_a_huge_scale_is_one_line(tmp_path: Path) -> None:
    """--scale 100000 ended in numpy's _ArrayMemoryError traceback (917 TiB canvas)."""
    result = pct_inprocess("record", str(PONG), "--max-frames", "50", "--scale", "100000",
                           "--out", str(tmp_path / "v.mp4"), timeout=HANG_GUARD)
    assert "--scale" in one_line_error(result)


def test_record_with_a_bitrate_no_encoder_takes_is_one_line(tmp_path: Path) -> None:
    """--bitrate 99999999999 (kbit/s) was taken, and OpenCV quietly clamped it."""
    result = pct_inprocess("record", str(PONG), "--max-frames", "50", "--bitrate",
                           "99999999999", "--out", str(tmp_path / "v.mp4"), timeout=HANG_GUARD)
    assert "--bitrate: expected a whole number from 1 to 1000000" in one_line_error(result)
    assert not (tmp_path / "v.mp4").exists()


# --- a full disk under a picture: the error names standard output, not the file --------------

def test_plot_to_a_full_disk_names_the_file(tmp_path: Path) -> None:
    trace = tmp_path / "t.csv"
    made = pct_inprocess("trace", str(PONG), "--max-frames", "60", "--out", str(trace))
    assert made.returncode == 0, made.stderr
    full = tmp_path / "full.png"
    full.symlink_to("/dev/full")
    result = pct_inprocess("plot", str(trace), "--out", str(full))
    error = [line for line in result.stderr.splitlines() if line.startswith("pct ")]
    assert result.returncode != 0 and "Traceback" not in result.stderr
    assert len(error) == 1 and "standard output" not in error[0] and str(full) in error[0], error


# --- eval --out '' writes into the current directory's default -------------------------------

def test_eval_out_empty_is_refused(tmp_path: Path) -> None:
    """explore refuses --out ''; eval silently wrote pct-eval/<spec>-... under the cwd."""
    result = pct_inprocess("eval", str(PONG), "--protocol", "spec", "--episodes", "1",
                           "--max-frames", "60", "--workers", "1", "--no-plot", "--out", "",
                           cwd=tmp_path)
    assert not (tmp_path / "pct-eval").exists()
    assert "--out" in one_line_error(result)


# --- a perception whose factory blocks: no time limit applies --------------------------------

SLOW_FACTORY = '''
import time
from pct_core import PerceptionProvider, hookimpl

class Perceiver:
    def __init__(self, params, env):
        time.sleep(3600)
    def reset(self, frame):
        pass
    def perceive(self, frame):
        return {"x": 0.0}

@hookimpl
def pct_register_perceptions(register):
    register(PerceptionProvider(name="slowfactory", signals={"x": "always 0"},
                                factory=Perceiver))
'''

SLOW_SPEC = """\
name: slowfactory
env: {id: BreakoutNoFrameskip-v4}
perception: {plugin: slowfactory}
units:
  hold: {perception: x, reference: 0}
actuator: {positive: RIGHT, negative: LEFT, launch: {enabled: false}}
"""


@pytest.fixture(scope="module")
def slow_factory(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, dict[str, str]]:
    root = tmp_path_factory.mktemp("slowfactory")
    site = install_made(root / "site", make_distribution(root, "pct-slowfactory", SLOW_FACTORY,
                                                        version="0.0.1"))
    spec = root / "slow.yaml"
    spec.write_text(SLOW_SPEC)
    path = os.pathsep.join(p for p in (str(site), os.environ.get("PYTHONPATH", "")) if p)
    return spec, {"PYTHONPATH": path}


@pytest.mark.parametrize("backend", [None, "serial"])
def test_a_blocking_factory_ends_at_the_episode_time_limit(slow_factory, tmp_path: Path,
                                                           backend: str | None) -> None:
    """`pct run` and `pct eval --backend serial` hung past --episode-timeout 2 (the process
    backend does stop it): the perceiver's construction is outside the watchdog."""
    spec, env = slow_factory
    if backend is None:
        args = ["run", str(spec), "--episodes", "1", "--max-frames", "200"]
    else:
        args = ["eval", str(spec), "--protocol", "spec", "--episodes", "1", "--max-frames",
                "200", "--backend", backend, "--no-plot", "--out", str(tmp_path / "e")]
    result = pct_inprocess(*args, "--episode-timeout", "2", "--step-timeout", "2", env=env,
                           timeout=HANG_GUARD)
    assert "time limit" in result.stderr + result.stdout, result.stderr


# --- found by the re-audit after the fixes ----------------------------------------------------

@pytest.mark.parametrize("command", [
    ["tune", str(PONG), "--protocol", "paper", "--episodes", "1", "--trials", "99999999999"],
    ["tune", str(PONG), "--protocol", "paper", "--episodes", "1", "--study", ""],
    ["record", str(PONG), "--out", "x.mp4", "--fps", "99999999999"],
    ["record", str(PONG), "--out", "x.mp4", "--history", "999999999"],
    ["reorganise", str(PONG), "--protocol", "paper", "--episodes", "99999999999"],
    ["reorganise", str(PONG), "--protocol", "paper", "--episodes", "1", "--out", ""],
])
def test_unbounded_options_of_the_re_audit_are_refused(command: list[str]) -> None:
    with pytest.raises(SystemExit) as stop:
        build_parser().parse_args(command)
    assert stop.value.code == 2


def test_new_refuses_the_name_of_an_installed_plugin(tmp_path: Path, capsys) -> None:
    """`pct new pong` scaffolded a package that would shadow the built-in plugin."""
    from pct_core.cli import main

    assert main(["new", "pong", "--out", str(tmp_path / "p")]) == 2
    assert "NAME 'pong' is taken: perception 'pong' is provided by plugin 'pong'" in \
        capsys.readouterr().err
    assert not (tmp_path / "p").exists()


def test_a_closed_standard_output_is_one_line() -> None:
    import subprocess
    import sys

    code = ("import sys; sys.stdout = None; from pct_core.cli import main; "
            "sys.exit(main(['schema']))")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert done.returncode == 2 and "Traceback" not in done.stderr
    assert done.stderr.strip() == "pct: error: standard output is closed; give the command " \
        "somewhere to write"


SLEEPY_IMPORT = '''
import time
time.sleep(3600)
'''


def test_a_plugin_that_blocks_at_import_fails_alone(tmp_path: Path) -> None:
    """`pct plugins` and every command that loads the plugins hung on a plugin module that never
    finished importing; it is one FAILED line after the import time limit, the rest plays."""
    site = install_made(tmp_path / "site", make_distribution(tmp_path, "pct-sleepyimport",
                                                            SLEEPY_IMPORT, version="0.0.1"))
    env = {"PYTHONPATH": str(site), "PCTAGENT_PLUGIN_IMPORT_SECONDS": "2"}
    listed = pct_inprocess("plugins", env=env, timeout=HANG_GUARD)
    assert listed.returncode == 0, listed.stderr
    failed = [line for line in (listed.stdout + listed.stderr).splitlines() if "FAILED" in line]
    assert len(failed) == 1 and "importing it took longer than its time limit of 2 s" in failed[0]
    assert "PCTAGENT_PLUGIN_IMPORT_SECONDS" in failed[0]
    validated = pct_inprocess("validate", str(PONG), env=env, timeout=HANG_GUARD)
    assert validated.returncode == 0, validated.stderr


# --- left by the re-audit, fixed with the third audit -----------------------------------------

OVERFLOW_SPEC = """\
name: overflow
env: {id: PongNoFrameskip-v4}
perception: {plugin: pong}
units:
  a: {perception: {signals: {paddle_y: 1.0}}, reference: 0, gain: 1e300}
  b: {perception: {signals: {paddle_y: 1.0}}, reference: {unit: a}, gain: 1e300, output: sign}
actuator: {positive: RIGHT, negative: LEFT}
"""


def test_a_unit_that_overflows_ends_the_episode_naming_the_unit(tmp_path: Path) -> None:
    """Gains of 1e300 made unit b's drive -inf, which `sign` turned back into a press: the
    episode played to its end on nonsense (exit 0)."""
    spec = tmp_path / "overflow.yaml"
    spec.write_text(OVERFLOW_SPEC)
    line = one_line_error(pct_inprocess("run", str(spec), "--max-frames", "200", timeout=HANG_GUARD),
                          code=1)
    assert "unit 'b'" in line and "is -inf" in line and "finite" in line, line
    out = tmp_path / "e"
    result = pct_inprocess("eval", str(spec), "--protocol", "spec", "--episodes", "1",
                     "--max-frames", "200", "--workers", "1", "--no-plot", "--out", str(out),
                     timeout=HANG_GUARD)
    assert result.returncode == 1 and "Traceback" not in result.stderr, result.stderr
    rows = (out / "episodes.csv").read_text()
    assert "unit 'b'" in rows and ",error," in rows, rows


def test_an_output_function_that_overflows_is_caught_too() -> None:
    """An integrator summing 1e308 per step reaches inf on its own output."""
    from pct_core.control.units import ControlUnit, Integrator
    from pct_core.errors import ControlError

    unit = ControlUnit("sum", 1.0, Integrator())
    unit.step(1e308, 0.0)
    with pytest.raises(ControlError, match="unit 'sum': its output function turned"):
        for _ in range(3):
            unit.step(1e308, 0.0)


def test_a_huge_plot_title_is_refused_at_once() -> None:
    """`pct plot --title` of 100,000 characters took 41 s to lay out."""
    with pytest.raises(SystemExit) as stop:
        build_parser().parse_args(["plot", "t.csv", "--out", "t.png", "--title", "x" * 100_000])
    assert stop.value.code == 2
    assert build_parser().parse_args(["plot", "t.csv", "--out", "t.png", "--title",
                                      "x" * 300]).title == "x" * 300


def _linked(tmp_path: Path, name: str, target: str | Path) -> Path:
    link = tmp_path / name
    link.symlink_to(target)
    return link


@pytest.mark.parametrize("command, name", [
    (["record", str(PONG), "--max-frames", "30"], "v.mp4"),
    (["trace", str(PONG), "--max-frames", "30"], "t.csv"),
    (["draw", str(PONG)], "d.png"),
    (["draw", str(PONG)], "d.dot"),
])
def test_every_command_writes_through_a_link_to_a_full_disk(tmp_path: Path, command: list[str],
                                                            name: str) -> None:
    """`pct record` replaced a link to /dev/full with a new video; trace, plot and draw wrote
    through it and reported the full disk. Now all do the latter, and keep the link."""
    link = _linked(tmp_path, name, "/dev/full")
    line = one_line_error(pct_inprocess(*command, "--out", str(link), "--force", timeout=HANG_GUARD),
                          code=1)  # an output's failure, as every command says it (draw too)
    assert "No space left on device" in line and name in line, line
    assert link.is_symlink()


def test_record_writes_through_a_link_to_a_file(tmp_path: Path) -> None:
    """The link stays; its target gets the video (OpenCV used to remove the link first)."""
    target = tmp_path / "elsewhere" / "video.mp4"
    target.parent.mkdir()
    target.write_bytes(b"old")
    link = _linked(tmp_path, "v.mp4", target)
    result = pct_inprocess("record", str(PONG), "--max-frames", "30", "--out", str(link), "--force",
                     timeout=HANG_GUARD)
    assert result.returncode == 0, result.stderr
    assert link.is_symlink() and target.stat().st_size > 1000
    assert sorted(p.name for p in tmp_path.iterdir()) == ["elsewhere", "v.mp4"]
    assert sorted(p.name for p in target.parent.iterdir()) == ["video.mp4"]  # no temporary left


def test_eval_writes_through_links_in_its_directory(tmp_path: Path) -> None:
    """`pct eval` replaced DIR/summary.json (a link to /dev/full) with a regular file; now the
    full disk is one line and the link is kept, and a link to a file gets the new summary."""
    out = tmp_path / "e"
    args = ["eval", str(PONG), "--protocol", "spec", "--episodes", "1", "--max-frames", "60",
            "--workers", "1", "--no-plot", "--out", str(out)]
    assert pct_inprocess(*args, timeout=HANG_GUARD).returncode == 0
    (out / "summary.json").unlink()
    link = _linked(out, "summary.json", "/dev/full")
    line = one_line_error(pct_inprocess(*args, timeout=HANG_GUARD), code=1)
    assert "summary.json: No space left on device" in line and link.is_symlink(), line
    link.unlink()
    kept = tmp_path / "kept.json"
    _linked(out, "summary.json", kept)
    assert pct_inprocess(*args, timeout=HANG_GUARD).returncode == 0
    assert (out / "summary.json").is_symlink() and '"spec_hash"' in kept.read_text()


def test_trace_into_a_pipe_nobody_reads_is_one_line(tmp_path: Path) -> None:
    """`pct trace --out FIFO --force` blocked for ever in open() waiting for a reader."""
    fifo = tmp_path / "t.csv"
    os.mkfifo(fifo)
    line = one_line_error(pct_inprocess("trace", str(PONG), "--max-frames", "30", "--out", str(fifo),
                                  "--force", timeout=HANG_GUARD))
    assert "a pipe no program reads from" in line, line


# --- found by the third audit -------------------------------------------------------------------

@pytest.mark.parametrize("entry, expected", [
    ("a" * 5000 + "/pong.yaml", "File name too long"),
    ("/dev/zero", "is not a regular file"),
])
def test_a_bench_manifest_entry_no_file_system_can_read_is_a_spec_problem(
        tmp_path: Path, entry: str, expected: str) -> None:
    """A 5,000-character spec path in a manifest ended with exit code 1 and an OSError line that
    named neither the manifest nor the line; /dev/zero was said not to exist."""
    manifest = tmp_path / "bench.yaml"
    manifest.write_text(f"games:\n  Pong: {entry}\n")
    line = one_line_error(pct_inprocess("bench", "--manifest", str(manifest), "--protocol", "paper",
                                  "--episodes", "1", "--out", str(tmp_path / "b"),
                                  timeout=HANG_GUARD))
    assert line.startswith(f"{manifest}:2: games.Pong: ") and expected in line, line


def test_thousands_of_problems_print_the_first_twenty(tmp_path: Path) -> None:
    """A manifest of 5,000 missing specs printed 5,000 lines."""
    manifest = tmp_path / "bench.yaml"
    manifest.write_text("games:\n" + "".join(f"  Pong{i}: x.yaml\n" for i in range(5000)))
    result = pct_inprocess("bench", "--manifest", str(manifest), "--protocol", "paper", "--episodes",
                     "1", "--out", str(tmp_path / "b"), timeout=HANG_GUARD)
    lines = result.stderr.splitlines()
    assert result.returncode == 2 and len(lines) == 21, lines[-3:]
    assert lines[-1] == f"{manifest}: 4980 more problem(s) not shown; fix these first"


def test_a_results_file_nested_too_deeply_is_one_line(tmp_path: Path) -> None:
    """`[[[[...` 100,000 deep as run.json gave a RecursionError traceback in `pct report`."""
    out = tmp_path / "e"
    made = pct_inprocess("eval", "Pong", "--agent", "random", "--protocol", "paper", "--episodes", "1",
                   "--max-frames", "60", "--workers", "1", "--no-plot", "--out", str(out))
    assert made.returncode == 0, made.stderr
    (out / "run.json").write_text("[" * 100_000 + "]" * 100_000)
    line = one_line_error(pct_inprocess("report", str(out), timeout=HANG_GUARD))
    assert "run.json" in line and "nested too deeply" in line, line


REORGANISING_PONG = PONG.read_text() + """
reorganisation:
  units: [distance]
  parameters: {gain: {low: 0.01, high: 10}}
"""


@pytest.mark.parametrize("name", ["reorganise.csv", "run.json"])
def test_reorganise_reads_its_files_with_a_size_cap(tmp_path: Path, name: str) -> None:
    """DIR/reorganise.csv or DIR/run.json linked to /dev/zero was read without end (4.6 GB
    resident in 20 s)."""
    spec = tmp_path / "pong.yaml"
    spec.write_text(REORGANISING_PONG)
    args = ["reorganise", str(spec), "--protocol", "spec", "--episodes", "1", "--max-frames",
            "60", "--out", str(tmp_path / "r")]
    assert pct_inprocess(*args).returncode == 0
    file = tmp_path / "r" / name
    file.unlink()
    file.symlink_to("/dev/zero")
    line = one_line_error(pct_inprocess(*args[:5], "2", *args[6:], timeout=HANG_GUARD))
    assert "a device, socket or pipe" in line, line


@pytest.mark.parametrize("game, words", [
    ("CartPole-v1", "'CartPole-v1' is not an ALE Atari game"),
    ("A" * 300, "is neither a spec file nor a game"),
])
def test_the_random_agent_refuses_what_is_not_an_atari_game(tmp_path: Path, game: str,
                                                             words: str) -> None:
    """`pct eval CartPole-v1 --agent random` played every episode into an error row (exit 1);
    a 300-character name ended in `File name too long` with exit code 1."""
    line = one_line_error(pct_inprocess("eval", game, "--agent", "random", "--protocol", "paper",
                                  "--episodes", "1", "--out", str(tmp_path / "e"),
                                  timeout=HANG_GUARD))
    assert words in line, line
    assert not (tmp_path / "e").exists()


@pytest.fixture(scope="module")
def short_trace(tmp_path_factory: pytest.TempPathFactory) -> Path:
    trace = tmp_path_factory.mktemp("trace") / "t.csv"
    made = pct_inprocess("trace", str(PONG), "--max-frames", "60", "--out", str(trace))
    assert made.returncode == 0, made.stderr
    return trace


def test_a_title_matplotlib_cannot_parse_is_one_line(short_trace: Path, tmp_path: Path) -> None:
    """`pct plot --title '$\\undefined$'` ended in matplotlib's ParseException traceback."""
    line = one_line_error(pct_inprocess("plot", str(short_trace), "--out", str(tmp_path / "p.png"),
                                  "--title", "$\\undefinedcommand$", timeout=HANG_GUARD))
    assert line.startswith("pct plot: error: --title") and "write a literal $ as \\$" in line
    assert not (tmp_path / "p.png").exists()


def test_a_still_on_a_full_disk_names_the_still_not_the_episode(tmp_path: Path) -> None:
    """`pct record --still 2` with the still linked to /dev/full said `episode with seed 0
    failed at step 2: OSError: [Errno 28] ...`, as if the game had failed."""
    _linked(tmp_path, "v-step2.png", "/dev/full")
    line = one_line_error(pct_inprocess("record", str(PONG), "--max-frames", "30", "--out",
                                  str(tmp_path / "v.mp4"), "--still", "2", timeout=HANG_GUARD),
                          code=1)
    assert line == f"pct record: error: {tmp_path / 'v-step2.png'}: No space left on device"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["v-step2.png"]  # no video, no temporary


SWITCHED = """\
name: switched
env: {id: PongNoFrameskip-v4}
perception: {plugin: pong}
units:
  pick: {switch: {function: selector, by: {signal: paddle_y}, inputs: [100, 150]}}
  move: {perception: paddle_y, reference: {unit: pick}, gain: 1}
actuator: {positive: RIGHT, negative: LEFT, input: move}
"""


def test_tune_refuses_a_parameter_of_a_switch(tmp_path: Path) -> None:
    """`--param units.pick.gain=0:1` on a switch was taken, and every trial's candidate was then
    refused (`a switch has no ... gain`): exit 1 after all the trials, no score."""
    spec = tmp_path / "switched.yaml"
    spec.write_text(SWITCHED)
    line = one_line_error(pct_inprocess("tune", str(spec), "--protocol", "spec", "--episodes", "1",
                                  "--trials", "2", "--param", "units.pick.gain=0:1", "--out",
                                  str(tmp_path / "t"), timeout=HANG_GUARD))
    assert "units.pick is a switch: it has no gain to tune" in line, line


def test_a_spec_path_of_thousands_of_characters_is_shown_cut(tmp_path: Path) -> None:
    """`pct run aaaa...(5,000).yaml` printed the whole name in its one line."""
    line = one_line_error(pct_inprocess("run", "a" * 5000 + ".yaml", cwd=tmp_path))
    assert len(line) < 300 and "(5005 characters)" in line and "File name too long" in line


def test_a_gif_longer_than_memory_allows_is_refused_up_front(tmp_path: Path) -> None:
    """`pct record pong.yaml --out x.gif` kept every frame in memory (1.8 GB resident after
    1,500 frames, a whole episode tens of GB); it is refused before playing, with the cap."""
    out = tmp_path / "x.gif"
    line = one_line_error(pct_inprocess("record", str(PONG), "--out", str(out), timeout=HANG_GUARD))
    assert "a GIF is held in memory until the episode ends, at most 968 video frames at " \
        "--scale 3 (no frame cap); give --max-frames 968 or less" in line, line
    assert not out.exists()
    line = one_line_error(pct_inprocess("record", str(PONG), "--out", str(out), "--max-frames", "969",
                                  timeout=HANG_GUARD))
    assert "(--max-frames 969)" in line


@pytest.mark.parametrize("command", [
    ["run", str(PONG)],
    ["eval", str(PONG), "--protocol", "spec"],
    ["bench", str(PONG), "--protocol", "paper"],
    ["tune", str(PONG), "--protocol", "spec", "--param", "units.distance.gain=0.05:0.2"],
])
def test_the_last_episode_s_seed_must_be_a_seed_too(tmp_path: Path, command: list[str]) -> None:
    """`--seed 4294967295 --episodes 2` played seed 2**32, which `pct run --seed` (the replay of
    one episode) refuses."""
    line = one_line_error(pct_inprocess(*command, "--seed", "4294967295", "--episodes", "2",
                                  *([] if command[0] == "run" else ["--out", str(tmp_path / "o")]),
                                  timeout=HANG_GUARD))
    assert "the last would play seed 4294967296, past the largest seed 4294967295; choose " \
        "--seed 4294967294 or less" in line, line
    assert not (tmp_path / "o").exists()


def test_a_directory_in_place_of_the_lock_file_is_one_line(tmp_path: Path) -> None:
    """`DIR/.lock` as a directory ended in `IsADirectoryError` with exit code 1."""
    (tmp_path / "e" / ".lock").mkdir(parents=True)
    line = one_line_error(pct_inprocess("eval", str(PONG), "--protocol", "spec", "--episodes", "1",
                                  "--max-frames", "60", "--workers", "1", "--out",
                                  str(tmp_path / "e"), timeout=HANG_GUARD))
    assert "cannot open its lock file" in line and "Is a directory" in line, line


def test_a_ray_address_nobody_listens_on_is_one_line_at_once(tmp_path: Path) -> None:
    """`--backend ray --address 127.0.0.1:1` retried for more than 120 s before failing."""
    pytest.importorskip("ray")
    line = one_line_error(run_pct("eval", str(PONG), "--protocol", "spec", "--episodes", "1",
                                  "--max-frames", "60", "--backend", "ray", "--address",
                                  "127.0.0.1:1", "--out", str(tmp_path / "e"),
                                  timeout=HANG_GUARD))
    assert "--address 127.0.0.1:1: no Ray cluster answers there" in line, line


def test_record_removes_what_a_killed_record_left(tmp_path: Path) -> None:
    """A `pct record` killed by SIGKILL half way leaves its temporary video beside --out (it
    never truncates --out itself); the next record of that --out removes it, and keeps the
    temporary of a writer still alive."""
    import subprocess
    import sys

    gone = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"],
                          capture_output=True, text=True, check=True).stdout.strip()
    stale = tmp_path / f".v.mp4.{gone}.0badcafe.tmp.mp4"
    alive = tmp_path / f".v.mp4.{os.getpid()}.0badcafe.tmp.mp4"
    stale.write_bytes(b"half a video")
    alive.write_bytes(b"being written")
    result = pct_inprocess("record", str(PONG), "--max-frames", "30", "--out", str(tmp_path / "v.mp4"),
                     timeout=HANG_GUARD)
    assert result.returncode == 0, result.stderr
    assert not stale.exists() and alive.exists() and (tmp_path / "v.mp4").stat().st_size > 1000


# --- found by the fourth audit ------------------------------------------------------------------

def test_a_file_that_appears_while_a_run_plays_is_kept_without_force(tmp_path: Path) -> None:
    """Two `pct trace` (record, draw, plot) runs started together on one new --out both passed
    the up-front check, and the second silently wrote over the first's file."""
    from pct_core.paths import OutputError, staged_output, write_output

    first = tmp_path / "first.csv"
    first.write_text("the first run's rows\n")
    with pytest.raises(OutputError, match="another run wrote it while this one played"):
        write_output(first, "the second run's rows\n", replace=False)
    with pytest.raises(OutputError, match="give --force to replace it"):
        with staged_output(first, replace=False) as staged:
            staged.write_text("the second run's rows\n")
    assert first.read_text() == "the first run's rows\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["first.csv"]  # no temporary left
    write_output(first, "replaced\n")  # with --force (replace=True) it is replaced
    assert first.read_text() == "replaced\n"


@pytest.mark.parametrize("command, name", [("trace", "t.csv"), ("record", "v.mp4")])
@pytest.mark.parametrize("stop", ["SIGINT", "SIGTERM"])
def test_an_interrupted_trace_or_record_keeps_the_file_it_would_replace(
        tmp_path: Path, stop: str, command: str, name: str) -> None:
    """`pct trace --force` over a complete trace, interrupted, left a partial trace instead;
    after SIGTERM a trace or a record left its temporary behind."""
    import signal
    import subprocess
    import time

    from support import pct_command

    out = tmp_path / name
    out.write_text("a complete earlier output\n")
    run = subprocess.Popen([*pct_command(), command, str(PONG), "--out", str(out), "--force"],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        deadline = time.monotonic() + HANG_GUARD
        while not any(p.name.startswith(f".{name}.") for p in tmp_path.iterdir()):
            assert run.poll() is None and time.monotonic() < deadline, run.communicate()
            time.sleep(0.05)
        time.sleep(0.5)  # the temporary is being written
        run.send_signal(getattr(signal, stop))
        _, err = run.communicate(timeout=HANG_GUARD)
    finally:
        if run.poll() is None:
            run.kill()
    assert run.returncode == 130, err
    assert out.read_text() == "a complete earlier output\n"
    assert [p.name for p in tmp_path.iterdir()] == [name]  # the temporary is gone too


def test_draw_tells_a_write_race_as_every_command_does(tmp_path: Path, monkeypatch) -> None:
    """`pct draw` said a file another run wrote meanwhile was a usage error (exit 2, its own
    words); it is an output error like trace's, record's and plot's: exit 1, the same line."""
    from pct_core.commands import draw

    out = tmp_path / "tree.dot"
    real = draw.hierarchy_graph

    def another_run_writes_first(checked):
        out.write_text("the other run's drawing\n")
        return real(checked)

    monkeypatch.setattr(draw, "hierarchy_graph", another_run_writes_first)
    result = pct_inprocess("draw", str(PONG), "--out", str(out), timeout=HANG_GUARD)
    line = one_line_error(result, code=1)
    assert f"{out}: another run wrote it while this one played; give --force" in line, line
    assert out.read_text() == "the other run's drawing\n"
