"""Plugin discovery through real entry points of installed distributions.

The docs/plugins.md example (a Kaboom! perception) and two deliberately broken
plugins are installed with pip into a temporary directory that is put on
PYTHONPATH, so `pct` finds them exactly as it would find any third-party
distribution: through its ``pctagent`` entry points.
"""

from __future__ import annotations

import importlib.metadata as metadata
from pathlib import Path

import pytest
from distributions import install_made, make_distribution, pip_install
from support import ROOT, pct_inprocess

EXAMPLE = ROOT / "docs" / "examples" / "kaboom"


@pytest.fixture(scope="module")
def site(tmp_path_factory) -> Path:
    """A directory holding the installed example and two broken plugin distributions."""
    root = tmp_path_factory.mktemp("plugins")
    broken_import = make_distribution(root, "broken-import", "raise ImportError('no such thing')\n")
    misspelled = make_distribution(root, "misspelled-hook", """\
        from pct_core import hookimpl

        @hookimpl
        def pct_register_perception(register):  # missing the final s
            pass
        """)
    target = root / "site"
    pip_install(target, EXAMPLE, broken_import, misspelled)
    return target


def test_a_made_distribution_installs_as_pip_installs_it(site, tmp_path):
    """tests/distributions.py's ``install_made`` (the fault tests' plugins) writes what pip
    wrote for the same project into ``site``: the same files, metadata and entry points."""
    project = make_distribution(tmp_path, "misspelled-hook", (site / "misspelled_hook" /
                                                              "__init__.py").read_text())
    made = install_made(tmp_path / "made", project)

    def installed(path: Path) -> tuple[object, ...]:
        [dist] = [d for d in metadata.distributions(path=[str(path)])
                  if d.metadata["Name"] == "misspelled-hook"]
        files = sorted(str(f) for f in dist.files or () if "__pycache__" not in str(f)
                       and f.name != "direct_url.json")
        sources = {f: (path / f).read_bytes() for f in files if not f.startswith(
            "misspelled_hook-9.9.9.dist-info/") or f.endswith(("entry_points.txt", "METADATA"))}
        return (dist.metadata["Name"], dist.version, sorted(dist.entry_points), files, sources)

    assert installed(made) == installed(site)


def pythonpath(site: Path) -> dict[str, str]:
    return {"PYTHONPATH": str(site)}


def test_plugins_lists_builtins_with_distribution_version_and_signals():
    result = pct_inprocess("plugins")
    assert result.returncode == 0, result.stderr
    out = result.stdout
    for name in ("breakout", "pong"):
        assert f"{name}  (pctagent " in out
        assert f"perception '{name}'" in out
    assert "paddle_x" in out and "ball_present" in out


def test_third_party_plugin_is_discovered_through_its_entry_point(site):
    result = pct_inprocess("plugins", env=pythonpath(site))
    assert result.returncode == 0, result.stderr
    assert "kaboom  (pct-kaboom-example 0.2.0)" in result.stdout
    assert "bucket_x" in result.stdout
    assert "[launch: FIRE while bomb_absent; needs obs_type rgb]" in result.stdout


def test_failed_plugins_are_reported_by_name_and_do_not_break_other_commands(site):
    result = pct_inprocess("plugins", env=pythonpath(site))
    assert result.returncode == 0
    assert "FAILED broken_import  (broken-import): failed to import broken_import" in result.stdout
    assert "no such thing" in result.stdout
    assert "FAILED misspelled_hook  (misspelled-hook)" in result.stdout
    assert "pct_register_perception" in result.stdout  # check_pending names the unknown hook
    validate = pct_inprocess("validate", str(ROOT / "hierarchies" / "breakout.yaml"),
                             env=pythonpath(site))
    assert validate.returncode == 0, validate.stderr


def test_the_example_hierarchy_plays_with_the_installed_plugin(site):
    result = pct_inprocess("run", str(EXAMPLE / "kaboom.yaml"), "--max-frames", "3000",
                           env=pythonpath(site))
    assert result.returncode == 0, result.stderr
    assert "episode 1: seed 0  score" in result.stdout


def test_disabling_autoload_keeps_only_the_builtins(site):
    env = {**pythonpath(site), "PCTAGENT_DISABLE_PLUGIN_AUTOLOAD": "1"}
    result = pct_inprocess("plugins", env=env)
    assert result.returncode == 0
    assert "breakout  (pctagent" in result.stdout
    assert "kaboom  (" not in result.stdout and "FAILED" not in result.stdout
    assert "not loaded" in result.stdout and "kaboom" in result.stdout
    enabled = pct_inprocess("plugins", env={**env, "PCTAGENT_PLUGINS": "kaboom"})
    assert "kaboom  (pct-kaboom-example 0.2.0)" in enabled.stdout


def test_unknown_plugin_error_mentions_failed_plugins(site, write_yaml):
    spec = (ROOT / "docs" / "examples" / "kaboom" / "kaboom.yaml").read_text()
    path = write_yaml(spec.replace("plugin: kaboom", "plugin: broken_import"))
    result = pct_inprocess("validate", str(path), env=pythonpath(site))
    assert result.returncode == 2
    assert "unknown perception plugin 'broken_import'" in result.stderr
    assert "plugins that failed to load: broken_import" in result.stderr


def test_plugin_api_paths_of_0_1_still_import():
    """Plugins written for 0.1 import from these modules; they stay aliases of pct_core.api."""
    import pct_core
    from pct_core import annotations, api, hookspecs, perception_api

    assert hookspecs.hookimpl is api.hookimpl is pct_core.hookimpl
    assert perception_api.PerceptionProvider is api.PerceptionProvider
    assert perception_api.EnvInfo is api.EnvInfo
    assert annotations.Box is api.Box is api.BoxMark and annotations.colour_of is api.colour_of
    assert api.Point is api.PointMark and api.Line is api.LineMark


def test_a_grayscale_spec_for_the_rgb_example_fails_validate_in_one_line(site, write_yaml):
    spec = (EXAMPLE / "kaboom.yaml").read_text()
    path = write_yaml(spec.replace("repeat_action_probability: 0.0}",
                                   "repeat_action_probability: 0.0, obs_type: grayscale}"))
    for command in ("validate", "run"):
        result = pct_inprocess(command, str(path), env=pythonpath(site))
        assert result.returncode == 2, result.stdout
        (line,) = result.stderr.strip().splitlines()
        assert line.startswith(f"{path}:6: env.kwargs.obs_type: perception 'kaboom' of plugin "
                               "'kaboom' (pct-kaboom-example) needs obs_type 'rgb' frames"), line
