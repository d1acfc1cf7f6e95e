"""The Space Invaders example (docs/examples/space_invaders): two action axes, installed and played.

The distribution is installed with pip into a temporary directory on PYTHONPATH, as any
third-party plugin would be; `pct trace` then plays a short real episode, in which the
horizontal and fire axes must combine into the game's RIGHTFIRE / LEFTFIRE actions.
"""

from __future__ import annotations

import csv
from pathlib import Path

import pytest
from distributions import pip_install
from support import ROOT, pct_inprocess

EXAMPLE = ROOT / "docs" / "examples" / "space_invaders"
SPEC = EXAMPLE / "space_invaders.yaml"


@pytest.fixture(scope="module")
def site(tmp_path_factory) -> dict[str, str]:
    return {"PYTHONPATH": str(pip_install(tmp_path_factory.mktemp("space_invaders"), EXAMPLE))}


def test_the_example_is_written_only_with_the_public_api():
    source = (EXAMPLE / "pct_space_invaders" / "plugin.py").read_text()
    imports = [line for line in source.splitlines() if line.startswith(("from pct", "import pct"))]
    assert imports and all(line.startswith(("from pct_core.api import", "from pct_perception"))
                           for line in imports), imports


def test_the_example_validates_and_plays_with_combined_actions(site, tmp_path: Path):
    assert pct_inprocess("validate", str(SPEC), env=site).returncode == 0
    trace = tmp_path / "trace.csv"
    result = pct_inprocess("trace", str(SPEC), "--max-frames", "2500", "--out", str(trace),
                           env=site)
    assert result.returncode == 0, result.stderr
    rows = list(csv.DictReader(trace.open()))
    actions = {row["action_meaning"] for row in rows}
    assert {"RIGHTFIRE", "LEFTFIRE", "FIRE", "RIGHT", "LEFT"} <= actions, actions
    assert "signal.press_rate_fire" in rows[0] and "signal.press_rate_horizontal" in rows[0]
    assert float(rows[-1]["score"]) > 0  # the aimed shots hit invaders


def test_the_example_drawing_shows_both_axes(site, tmp_path: Path):
    out = tmp_path / "tree.dot"
    result = pct_inprocess("draw", str(SPEC), "--out", str(out), env=site)
    assert result.returncode == 0, result.stderr
    dot = out.read_text()
    assert 'unit_move -> actuator [' in dot and 'label="horizontal"' in dot
    assert 'unit_aligned -> actuator [' in dot and 'label="fire"' in dot
    assert "horizontal: + RIGHT - LEFT" in dot and "fire: + FIRE, dead band 0" in dot


def test_the_perceiver_on_real_frames(monkeypatch):
    """The cannon starts on columns 34-40; the invaders are above it; overlays are three shapes."""
    monkeypatch.syspath_prepend(str(EXAMPLE))
    from pct_space_invaders.plugin import SpaceInvadersParams, SpaceInvadersPerceiver

    from pct_core.api import EnvInfo, LineMark, PointMark
    from pct_core.binding.envs import make_env
    from pct_core.spec.model import EnvSpec

    env = make_env(EnvSpec(id="ALE/SpaceInvaders-v5",
                           kwargs={"frameskip": 1, "repeat_action_probability": 0.0}))
    try:
        frame, _ = env.reset(seed=0)
        for _ in range(200):  # the cannon appears after the start-up animation
            frame, *_ = env.step(0)
        info = EnvInfo("ALE/SpaceInvaders-v5", frame.shape, "rgb", 1, ())
        perceiver = SpaceInvadersPerceiver(SpaceInvadersParams(), info)
        perceiver.reset(frame)
        signals = perceiver.perceive(frame)
    finally:
        env.close()
    assert signals["cannon_x"] == 37.0 and signals["invaders_present"] == 1.0
    assert 20 <= signals["invader_x"] <= 140 and signals["bomb_near"] == 0.0
    assert signals["target_x"] == signals["invader_x"]
    shapes = perceiver.annotations()
    assert [type(s) for s in shapes] == [PointMark, LineMark, PointMark]
