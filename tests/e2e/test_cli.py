"""`pct` as a user runs it, on the real emulator: the console script as a real subprocess (a
few smoke tests, and the check that running `pct` in this process gives what the console script
gives), then each behaviour in this process."""

import re

import pytest
from support import ALE_BANNER, HIERARCHIES, pct_inprocess, run_pct

from pct_core import __version__

pytestmark = pytest.mark.slow(seconds=13)

EPISODE = re.compile(r"episode 1: seed (\d+)  score (-?\d+)  frames (\d+)")
WALL = re.compile(r"\d+\.\d+ s\b|\(\d+ frames/s\)")
"""The wall time a run prints (it differs between two runs)."""


@pytest.mark.parametrize("game", ["breakout", "pong"])
def test_run_plays_a_short_episode_and_reports_the_score(game):
    result = run_pct("run", str(HIERARCHIES / f"{game}.yaml"), "--episodes", "1",
                     "--max-frames", "2000")
    assert result.returncode == 0, result.stderr
    match = EPISODE.search(result.stdout)
    assert match, result.stdout
    assert int(match.group(3)) >= 2000 or "game over" in result.stdout
    assert "summary: 1 episode(s)" in result.stdout


@pytest.mark.parametrize("args", [
    ["run", str(HIERARCHIES / "pong.yaml"), "--max-frames", "300", "--seed", "3"],
    ["validate", str(HIERARCHIES / "breakout.yaml"), "no-such.yaml"],
    ["run", str(HIERARCHIES / "breakout.yaml"), "--episodes", "0"],
])
def test_in_process_pct_gives_what_the_console_script_gives(args):
    """What the tests run with pct_inprocess holds for the console script too: the same exit
    code, standard output (but the wall time) and standard error (but ALE's banner, which
    native code prints)."""
    process, inprocess = run_pct(*args), pct_inprocess(*args)
    assert process.returncode == inprocess.returncode
    assert WALL.sub("", process.stdout) == WALL.sub("", inprocess.stdout)
    assert [line for line in process.stderr.splitlines() if not line.startswith(ALE_BANNER)] \
        == inprocess.stderr.splitlines()


def test_in_process_pct_refuses_a_pythonpath_that_would_shadow_an_imported_module(tmp_path):
    """A directory on PYTHONPATH that hides an installed module works in a new process only
    (the module is imported here already): pct_inprocess says so rather than run unshadowed."""
    import yaml  # noqa: F401  (imported here, as pct imports it)

    (tmp_path / "yaml").mkdir()
    (tmp_path / "yaml" / "__init__.py").write_text("raise ImportError('hidden')\n")
    with pytest.raises(ValueError, match="shadows yaml, already imported"):
        pct_inprocess("schema", env={"PYTHONPATH": str(tmp_path)})


def test_same_spec_and_seed_give_the_same_score():
    args = ("run", str(HIERARCHIES / "breakout.yaml"), "--seed", "7", "--max-frames", "3000",
            "--noop-max", "30")
    first, second = pct_inprocess(*args), pct_inprocess(*args)
    assert first.returncode == second.returncode == 0
    assert EPISODE.search(first.stdout).groups() == EPISODE.search(second.stdout).groups()


def test_version():
    result = run_pct("--version")
    assert result.returncode == 0 and __version__ in result.stdout


@pytest.mark.parametrize("command", [[], ["run"], ["validate"], ["schema"], ["plugins"]])
def test_help_explains_every_option(command):
    result = pct_inprocess(*command, "--help")
    assert result.returncode == 0
    assert "usage: pct" in result.stdout
    if command == ["run"]:
        for option in ("--episodes", "--seed", "--max-frames", "--render", "--noop-max"):
            assert option in result.stdout


def test_render_without_a_display_is_a_one_line_error():
    result = pct_inprocess("run", str(HIERARCHIES / "breakout.yaml"), "--render",
                           env={"DISPLAY": "", "WAYLAND_DISPLAY": ""})
    assert result.returncode == 2
    assert result.stderr.strip().count("\n") == 0
    assert "--render needs a display" in result.stderr


def test_missing_spec_file_is_a_one_line_error():
    result = pct_inprocess("run", "no-such.yaml")
    assert result.returncode == 2
    assert result.stderr.strip() == "no-such.yaml: (top level): file not found"


@pytest.mark.parametrize("args, message", [
    (["--episodes", "0"], "argument --episodes: expected a whole number from 1 to 100000, got 0"),
    (["--seed", "x"], "argument --seed: expected a whole number from 0 to 4294967295, got 'x'"),
])
def test_bad_arguments_name_the_option_and_value(args, message):
    result = pct_inprocess("run", str(HIERARCHIES / "breakout.yaml"), *args)
    assert result.returncode == 2
    assert message in result.stderr and "Traceback" not in result.stderr


def test_schema_is_json_with_the_top_level_keys():
    import json
    result = pct_inprocess("schema")
    schema = json.loads(result.stdout)
    assert set(schema["properties"]) >= {"env", "perception", "units", "actuator", "run"}
    assert schema["additionalProperties"] is False


def test_help_and_one_verb_import_only_what_they_need():
    """`pct --help` loads no verb's module and none of the emulator, pydantic or numpy; `pct
    validate` loads its own module only (the speed of `pct --help` follows from this; it is
    measured by benchmarks, not here)."""
    import subprocess
    import sys

    code = ("import sys\nfrom pct_core.cli import main\ntry:\n    main(sys.argv[1:])\n"
            "except SystemExit:\n    pass\n"
            "heavy = ('gymnasium', 'ale_py', 'pydantic', 'numpy', 'cv2', 'pluggy')\n"
            "print(sorted(m for m in sys.modules if m.split('.')[0] in heavy and '.' not in m))\n"
            "print(sorted(m for m in sys.modules if m.startswith('pct_core.commands.')))")
    shown = subprocess.run([sys.executable, "-c", code, "--help"], capture_output=True,
                           text=True, check=True).stdout.splitlines()
    assert shown[-2:] == ["[]", "[]"]
    shown = subprocess.run([sys.executable, "-c", code, "validate", "--help"],
                           capture_output=True, text=True, check=True).stdout.splitlines()
    assert shown[-1] == "['pct_core.commands.validate']"
