"""The control-graph example in docs/examples/graph: it validates, draws, and plays like breakout.yaml."""

from pathlib import Path

import pytest
from support import ROOT, pct_inprocess

EXAMPLES = sorted((ROOT / "docs" / "examples" / "graph").glob("*.yaml"))


@pytest.mark.parametrize("path", EXAMPLES, ids=[p.stem for p in EXAMPLES])
def test_every_graph_example_validates(path: Path):
    result = pct_inprocess("validate", str(path))
    assert result.returncode == 0, result.stderr


def _episode_line(spec: Path) -> str:
    result = pct_inprocess("run", str(spec), "--seed", "3", "--max-frames", "3000")
    assert result.returncode == 0, result.stderr
    line = next(line for line in result.stdout.splitlines() if line.startswith("episode 1:"))
    return "  ".join(line.split("  ")[1:4])  # score, frames, lives: not the wall time


def test_the_perceptual_example_plays_like_breakout_yaml_until_the_aim_acts():
    example = ROOT / "docs" / "examples" / "graph" / "breakout-graph.yaml"
    assert _episode_line(example) == _episode_line(ROOT / "hierarchies" / "breakout.yaml")


def test_the_example_draws_two_units_on_level_one(tmp_path):
    out = tmp_path / "g.dot"
    example = ROOT / "docs" / "examples" / "graph" / "breakout-graph.yaml"
    result = pct_inprocess("draw", str(example), "--out", str(out))
    assert result.returncode == 0, result.stderr
    dot = out.read_text()
    assert "rank=same; unit_gap; unit_distance;" in dot
    assert 'unit_gap -> unit_distance' in dot and 'unit_gap -> unit_position' in dot


def test_trace_and_plot_show_both_units_of_level_one(tmp_path):
    example = ROOT / "docs" / "examples" / "graph" / "breakout-graph.yaml"
    trace = tmp_path / "t.csv"
    result = pct_inprocess("trace", str(example), "--max-frames", "400", "--out", str(trace))
    assert result.returncode == 0, result.stderr
    header = trace.read_text().splitlines()[0].split(",")
    assert "L1.gap.perception" in header and "L1.distance.perception" in header
    picture = tmp_path / "t.png"
    result = pct_inprocess("plot", str(trace), "--out", str(picture))
    assert result.returncode == 0, result.stderr
    assert picture.stat().st_size > 0
