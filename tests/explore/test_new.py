"""`pct new NAME`: the scaffolded distribution installs with pip, validates and plays."""

from __future__ import annotations

from distributions import pip_install
from support import pct_inprocess


def test_new_plugin_installs_validates_and_plays(tmp_path):
    project = tmp_path / "pct-catcher"
    made = pct_inprocess("new", "catcher", "--env", "BreakoutNoFrameskip-v4", "--out", str(project))
    assert made.returncode == 0, made.stderr
    plugin = (project / "pct_catcher" / "plugin.py").read_text()
    assert "from pct_core.api import EnvInfo, PerceptionProvider, hookimpl" in plugin
    imports = [line for line in plugin.splitlines() if line.startswith(("import ", "from "))]
    assert all(line.split()[1].split(".")[0] in {"__future__", "numpy", "pydantic", "pct_core"}
               for line in imports), imports  # the plugin API only (besides numpy, pydantic)
    site = pip_install(tmp_path / "site", project)
    env = {"PYTHONPATH": str(site)}
    listed = pct_inprocess("plugins", env=env)
    assert "catcher  (pct-catcher 0.1.0)" in listed.stdout
    spec = project / "hierarchies" / "catcher.yaml"
    validate = pct_inprocess("validate", str(spec), env=env)
    assert validate.returncode == 0, validate.stderr
    played = pct_inprocess("run", str(spec), "--max-frames", "1500", env=env)
    assert played.returncode == 0, played.stderr
    assert "episode 1: seed 0  score" in played.stdout


def test_new_plugin_without_fire_disables_launch(tmp_path):
    project = tmp_path / "pct-bags"
    made = pct_inprocess("new", "bags", "--env", "ALE/LostLuggage-v5", "--out", str(project))
    assert made.returncode == 0, made.stderr
    assert "launch: {enabled: false}" in (project / "hierarchies" / "bags.yaml").read_text()


def test_new_rejects_a_bad_name_and_a_used_directory_in_one_line(tmp_path):
    bad = pct_inprocess("new", "My-Game", "--out", str(tmp_path / "x"))
    assert bad.returncode == 2 and len(bad.stderr.strip().splitlines()) == 1
    assert "lower-case letters and digits" in bad.stderr
    used = tmp_path / "used"
    used.mkdir()
    (used / "keep.txt").write_text("mine")
    again = pct_inprocess("new", "game", "--out", str(used))
    assert again.returncode == 2 and "not an empty directory" in again.stderr
    assert (used / "keep.txt").read_text() == "mine"
