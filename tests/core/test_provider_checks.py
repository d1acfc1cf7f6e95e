"""What a provider declares is checked before the game starts: reserved names and its needs."""

from __future__ import annotations

import pytest
from core.fixtures import SIGNALS, DictPerceiver

from pct_core.api import PerceptionProvider
from pct_core.binding.check import check_spec, is_reserved_signal
from pct_core.errors import SpecError
from pct_core.plugins.registry import PluginInfo, PluginRegistry
from pct_core.spec.load import load_spec

SPEC = """\
name: t
env:
  id: BreakoutNoFrameskip-v4{kwargs}
perception:
  plugin: p
units:
  u: {{perception: a}}
actuator: {{positive: RIGHT, negative: LEFT, launch: {{enabled: false}}}}
"""


def problems(tmp_path, provider: PerceptionProvider, kwargs: str = "") -> list[str]:
    path = tmp_path / "s.yaml"
    path.write_text(SPEC.format(kwargs=kwargs))
    registry = PluginRegistry(plugins=[PluginInfo("myplugin", "my-dist", "1.0", (provider,))])
    with pytest.raises(SpecError) as info:
        check_spec(load_spec(path), registry)
    return [str(p) for p in info.value.problems]


def provider(**kwargs) -> PerceptionProvider:
    return PerceptionProvider(**{"name": "p", "signals": SIGNALS, "factory": DictPerceiver,
                                 **kwargs})


@pytest.mark.parametrize("name", ["press_rate", "press_rate_fire", "episode_step",
                                  "episode_frame"])
def test_a_provider_declaring_a_core_signal_is_refused_naming_the_plugin(tmp_path, name):
    (line,) = problems(tmp_path, provider(signals={**SIGNALS, name: "mine"}))
    assert line.endswith(f"s.yaml:5: perception.plugin: perception 'p' of plugin 'myplugin' "
                         f"(my-dist) declares the reserved core signal '{name}': press_rate and "
                         "press_rate_<axis> are the actuator's, episode_step and episode_frame the "
                         "core's clocks (new after 0.1.0); the plugin must rename them")


def test_reserved_names():
    assert is_reserved_signal("press_rate") and is_reserved_signal("press_rate_vertical")
    assert not is_reserved_signal("pressure") and not is_reserved_signal("ball_press_rate")


def test_a_provider_needing_rgb_refuses_a_grayscale_spec_at_the_obs_type_line(tmp_path):
    (line,) = problems(tmp_path, provider(requires_obs_type="rgb"),
                       kwargs="\n  kwargs: {obs_type: grayscale}")
    assert line.endswith("s.yaml:4: env.kwargs.obs_type: perception 'p' of plugin 'myplugin' "
                         "(my-dist) needs obs_type 'rgb' frames, not 'grayscale'; set "
                         "env.kwargs.obs_type: rgb")


def test_a_requirement_against_the_env_default_names_the_env_id(tmp_path):
    (line,) = problems(tmp_path, provider(requires_obs_type="grayscale"))
    assert line.endswith("s.yaml:3: env.id: perception 'p' of plugin 'myplugin' (my-dist) needs "
                         "obs_type 'grayscale' frames, not 'rgb' (BreakoutNoFrameskip-v4's "
                         "default); set env.kwargs.obs_type: grayscale")


def test_a_met_requirement_passes(tmp_path):
    path = tmp_path / "s.yaml"
    path.write_text(SPEC.format(kwargs=""))
    registry = PluginRegistry(plugins=[PluginInfo("myplugin", "my-dist", "1.0",
                                                  (provider(requires_obs_type="rgb"),))])
    assert check_spec(load_spec(path), registry).env_info.obs_type == "rgb"
