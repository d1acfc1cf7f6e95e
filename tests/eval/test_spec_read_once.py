"""Each command reads its spec file once and hands the loaded spec down (issue 26).

``pct eval`` used to read the file three times in the parent (the protocol fit,
the plan, the check) and ``pct tune`` five; the workers get the plan's data, not
the file. Counted at the one function that reads a spec file's text, while the
real command plays a short real episode.
"""

from __future__ import annotations

from pathlib import Path

import pytest

import pct_core.spec.load as spec_load
from pct_core.cli import main
from support import HIERARCHIES

BREAKOUT = HIERARCHIES / "breakout.yaml"
V5 = HIERARCHIES / "breakout-v5.yaml"
REORGANISATION = """
reorganisation:
  units: [distance, press]
  parameters:
    gain: {low: 0.005, high: 20.0}
  seed: 3
"""


@pytest.fixture
def reads(monkeypatch) -> list[str]:
    """The spec files read (by name) while the test runs."""
    seen: list[str] = []
    real = spec_load.read_text_file

    def counting(path, **kwargs):  # noqa: ANN001, ANN202 - the wrapped function's signature
        seen.append(Path(path).name)
        return real(path, **kwargs)

    monkeypatch.setattr(spec_load, "read_text_file", counting)
    return seen


def _copy(tmp_path: Path, source: Path, extra: str = "") -> Path:
    spec = tmp_path / f"own-{source.name}"
    spec.write_text(source.read_text(encoding="utf-8") + extra, encoding="utf-8")
    return spec


def test_eval_reads_its_spec_once(tmp_path, reads, capsys):
    spec = _copy(tmp_path, BREAKOUT)
    code = main(["eval", str(spec), "--protocol", "paper", "--episodes", "2", "--backend", "serial", "--max-frames",
                 "200", "--no-plot", "--out", str(tmp_path / "out")])
    assert code == 0, capsys.readouterr().err
    assert reads.count(spec.name) == 1, reads
    assert (tmp_path / "out" / "episodes.csv").is_file()


def test_tune_reads_its_spec_once(tmp_path, reads, capsys):
    spec = _copy(tmp_path, V5)
    code = main(["tune", str(spec), "--protocol", "machado", "--trials", "2", "--episodes", "1",
                 "--max-frames", "200", "--param", "units.distance.gain=0.1:1", "--no-bar",
                 "--out", str(tmp_path / "out")])
    assert code == 0, capsys.readouterr().err
    assert reads.count(spec.name) == 1, reads


def test_reorganise_reads_its_spec_once(tmp_path, reads, capsys):
    spec = _copy(tmp_path, BREAKOUT, REORGANISATION)
    code = main(["reorganise", str(spec), "--protocol", "paper", "--episodes", "1",
                 "--max-frames", "300",
                 "--out", str(tmp_path / "out")])
    assert code == 0, capsys.readouterr().err
    assert reads.count(spec.name) == 1, reads


def test_bench_reads_each_spec_once_for_the_hierarchy_and_the_random_agent(tmp_path, reads,
                                                                           capsys):
    spec = _copy(tmp_path, BREAKOUT)
    code = main(["bench", str(spec), "--protocol", "paper", "--episodes", "1", "--max-frames",
                 "200", "--backend", "serial", "--no-plot", "--out", str(tmp_path / "out")])
    assert code == 0, capsys.readouterr().err
    assert reads.count(spec.name) == 1, reads
