"""Protocol fit: `pct eval` refuses a protocol whose frameskip is not the one the spec is written for."""

from __future__ import annotations

import shutil

import pytest
from eval_support import BREAKOUT, one_line_error
from support import HIERARCHIES, run_pct

from pct_core.evaluation.fit import written_for_frameskip


@pytest.mark.parametrize("spec, protocol, message", [
    ("breakout.yaml", "machado",
     "breakout.yaml is written for frameskip 1 (BreakoutNoFrameskip-v4); the machado protocol "
     "plays frameskip 4: use {dir}/breakout-v5.yaml, or --force to play it anyway"),
    ("pong-v5.yaml", "paper",
     "pong-v5.yaml is written for frameskip 4 (ALE/Pong-v5); the paper protocol plays "
     "frameskip 1: use {dir}/pong-paper.yaml or {dir}/pong.yaml, or --force to play it anyway"),
])
def test_a_spec_for_another_frameskip_is_refused_naming_the_one_that_fits(tmp_path, spec,
                                                                          protocol, message):
    out = tmp_path / "r"
    result = run_pct("eval", str(HIERARCHIES / spec), "--protocol", protocol, "--episodes", "1",
                     "--out", str(out))
    assert result.returncode == 2
    assert one_line_error(result).endswith(message.format(dir=HIERARCHIES))
    assert not out.exists()


def test_a_spec_with_no_fitting_neighbour_says_so(tmp_path):
    alone = tmp_path / "breakout.yaml"
    shutil.copy(BREAKOUT, alone)
    result = run_pct("eval", str(alone), "--protocol", "machado", "--episodes", "1",
                     "--out", str(tmp_path / "r"))
    assert result.returncode == 2
    assert one_line_error(result).endswith(
        "the machado protocol plays frameskip 4: no spec beside it is; --force plays it anyway")


def test_specs_written_for_the_protocols_frameskip_are_played(tmp_path):
    assert written_for_frameskip("BreakoutNoFrameskip-v4", {}) == 1
    assert written_for_frameskip("ALE/Breakout-v5", {}) == 4
    assert written_for_frameskip("ALE/Breakout-v5", {"frameskip": 1}) == 1
    assert written_for_frameskip("Breakout-v4", {}) is None  # a random frameskip: not checked
    result = run_pct("eval", str(HIERARCHIES / "breakout-v5.yaml"), "--protocol", "machado",
                     "--episodes", "1", "--max-frames", "400", "--no-plot", "--backend", "serial",
                     "--out", str(tmp_path / "r"))
    assert result.returncode == 0, result.stderr
    assert "written for frameskip" not in result.stderr
