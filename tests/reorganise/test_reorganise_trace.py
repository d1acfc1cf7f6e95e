"""`pct trace --reorganising` and `pct plot` of it, on the real emulator (short Breakout episodes).

- the trace plays the episode `pct reorganise` plays (the same score, the same learnt values
  in its last row as in reorganise.csv);
- ``reorg.measured`` is 1 exactly on the steps the gate opens, and the parameters change
  only on them;
- `pct plot` draws the reorganisation's panels; a spec without the section is a one-line
  error.
"""

from __future__ import annotations

import csv
from pathlib import Path

import pytest
from support import HIERARCHIES, one_line_error, pct_inprocess

from pct_core.observe.trace import read_trace

BREAKOUT = HIERARCHIES / "breakout.yaml"
SECTION = """
reorganisation:
  units: [distance, direction, position, press]
  together: true
  error_of: [distance]
  parameters:
    gain: {low: 0.005, high: 20.0}
  measure: absolute
  leak: 0.3
  every: 2
  rate: 0.3
  seed: 0
  gate: {signal: steps_to_landing, below: 1.5}
"""
FRAMES = "1500"
KNOBS = ("distance.gain", "direction.gain", "position.gain", "press.gain")


@pytest.fixture(scope="module")
def traced(tmp_path_factory) -> tuple[Path, Path]:
    """The spec and its reorganising trace of seed 0 (paper protocol's 30 no-op starts)."""
    tmp = tmp_path_factory.mktemp("trace")
    spec = tmp / "breakout-gated.yaml"
    spec.write_text(BREAKOUT.read_text(encoding="utf-8") + SECTION, encoding="utf-8")
    out = tmp / "trace.csv"
    result = pct_inprocess("trace", str(spec), "--reorganising", "--seed", "0", "--noop-max",
                           "30", "--max-frames", FRAMES, "--out", str(out), timeout=300)
    assert result.returncode == 0, result.stderr
    return spec, out


def test_the_trace_plays_the_episode_pct_reorganise_plays(traced, tmp_path):
    spec, out = traced
    run = pct_inprocess("reorganise", str(spec), "--protocol", "paper", "--episodes", "1",
                        "--seed", "0", "--max-frames", FRAMES, "--out", str(tmp_path / "r"),
                        timeout=300)
    assert run.returncode == 0, run.stderr
    with open(tmp_path / "r" / "reorganise.csv", newline="", encoding="utf-8") as handle:
        (row,) = list(csv.DictReader(handle))
    trace = read_trace(out)
    assert trace.columns["score"][-1] == float(row["score"]) > 0
    for knob in KNOBS:
        assert trace.columns[f"reorg.{knob}"][-1] == pytest.approx(float(row[knob]), rel=1e-5)
    assert trace.columns[f"reorg.{KNOBS[0]}"][0] != trace.columns[f"reorg.{KNOBS[0]}"][-1]


def test_measured_is_the_gate_and_the_parameters_move_only_on_measured_steps(traced):
    trace = read_trace(traced[1])
    measured = trace.columns["reorg.measured"]
    gate = trace.columns["signal.steps_to_landing"] < 1.5
    assert list(measured == 1.0) == list(gate) and 0 < gate.sum() < len(trace)
    moved = trace.columns["reorg.press.gain"][1:] != trace.columns["reorg.press.gain"][:-1]
    assert moved.any() and gate[1:][moved].all()
    # every: 2: the walk steps on every second measured step
    assert moved.sum() <= gate.sum() // 2
    measure = trace.columns["reorg.measure.all"]
    assert (measure[gate] >= 0).all()


def test_plot_draws_the_reorganisation(traced, tmp_path):
    pytest.importorskip("matplotlib")
    picture = tmp_path / "trace.png"
    result = pct_inprocess("plot", str(traced[1]), "--out", str(picture), timeout=300)
    assert result.returncode == 0, result.stderr
    # the same trace without the reorg.* columns: two panels fewer, so a shorter picture
    with open(traced[1], newline="", encoding="utf-8") as handle:
        rows = list(csv.reader(handle))
    keep = [i for i, name in enumerate(rows[0]) if not name.startswith("reorg.")]
    plain = tmp_path / "plain.csv"
    with open(plain, "w", newline="", encoding="utf-8") as handle:
        csv.writer(handle).writerows([[row[i] for i in keep] for row in rows])
    plain_picture = tmp_path / "plain.png"
    result = pct_inprocess("plot", str(plain), "--out", str(plain_picture), timeout=300)
    assert result.returncode == 0, result.stderr
    assert png_height(picture) > png_height(plain_picture)


def png_height(path: Path) -> int:
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    return int.from_bytes(data[20:24], "big")  # IHDR: width, then height


def test_a_spec_without_the_section_cannot_trace_reorganising(tmp_path):
    message = one_line_error(pct_inprocess("trace", str(BREAKOUT), "--reorganising",
                                           "--max-frames", "10", "--out",
                                           str(tmp_path / "t.csv")))
    assert "--reorganising needs a reorganisation: section" in message
    assert not (tmp_path / "t.csv").exists()
