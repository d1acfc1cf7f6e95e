"""Protocol fit: `pct eval` refuses a protocol whose frameskip is not the one the spec is written for."""

from __future__ import annotations

import shutil

import pytest
from eval_support import BREAKOUT, one_line_error
from support import HIERARCHIES, pct_inprocess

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
    result = pct_inprocess("eval", str(HIERARCHIES / spec), "--protocol", protocol,
                           "--episodes", "1", "--out", str(out))
    assert result.returncode == 2
    assert one_line_error(result).endswith(message.format(dir=HIERARCHIES))
    assert not out.exists()


def test_a_spec_with_no_fitting_neighbour_says_so(tmp_path):
    alone = tmp_path / "breakout.yaml"
    shutil.copy(BREAKOUT, alone)
    result = pct_inprocess("eval", str(alone), "--protocol", "machado", "--episodes", "1",
                           "--out", str(tmp_path / "r"))
    assert result.returncode == 2
    assert one_line_error(result).endswith(
        "the machado protocol plays frameskip 4: no spec beside it is; --force plays it anyway")


def test_specs_written_for_the_protocols_frameskip_are_played(tmp_path):
    assert written_for_frameskip("BreakoutNoFrameskip-v4", {}) == 1
    assert written_for_frameskip("ALE/Breakout-v5", {}) == 4
    assert written_for_frameskip("ALE/Breakout-v5", {"frameskip": 1}) == 1
    assert written_for_frameskip("Breakout-v4", {}) is None  # a random frameskip: not checked
    result = pct_inprocess("eval", str(HIERARCHIES / "breakout-v5.yaml"), "--protocol",
                           "machado", "--episodes", "1", "--max-frames", "400", "--no-plot",
                           "--backend", "serial", "--out", str(tmp_path / "r"))
    assert result.returncode == 0, result.stderr
    assert "written for frameskip" not in result.stderr


def _both_frameskips(tmp_path):
    """kaboom-objects.yaml declared for frameskips 1 and 4 (env.frameskips)."""
    text = (HIERARCHIES / "kaboom-objects.yaml").read_text(encoding="utf-8")
    if "frameskips:" not in text:
        text = text.replace("  kwargs: {frameskip: 1,", "  frameskips: [1, 4]\n  kwargs: {frameskip: 1,")
    assert text.count("frameskips: [1, 4]") == 1
    spec = tmp_path / "kaboom-both.yaml"
    spec.write_text(text, encoding="utf-8")
    return spec


def test_a_spec_written_for_several_frameskips_fits_each_of_their_protocols(tmp_path):
    from pct_core.evaluation.fit import check_fit
    from pct_core.evaluation.protocols import PROTOCOLS
    from pct_core.spec.load import load_spec

    spec = _both_frameskips(tmp_path)
    env = load_spec(spec).spec.env
    assert env.frameskips == [1, 4]
    for protocol in ("paper", "machado", "spec"):
        check_fit(str(spec), env, PROTOCOLS[protocol])  # no error
    only_four = spec.read_text(encoding="utf-8").replace("frameskips: [1, 4]", "frameskips: [4]")
    spec.write_text(only_four, encoding="utf-8")
    with pytest.raises(Exception, match="written for frameskip 4 .*the paper protocol plays "
                                        "frameskip 1"):
        check_fit(str(spec), load_spec(spec).spec.env, PROTOCOLS["paper"])


def test_repeated_frameskips_are_refused_in_one_line(tmp_path, capsys):
    from pct_core.cli import main

    spec = _both_frameskips(tmp_path)
    spec.write_text(spec.read_text(encoding="utf-8").replace("[1, 4]", "[4, 4]"),
                    encoding="utf-8")
    assert main(["validate", str(spec)]) == 2
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and "frameskips must be distinct, got [4, 4]" in err


def test_tune_refuses_a_protocol_of_another_frameskip_as_eval_does(tmp_path, capsys):
    """Issue 25 (3): `pct tune breakout-v5.yaml --protocol paper` ran; `pct eval` refused it."""
    from pct_core.cli import main

    out = tmp_path / "t"
    code = main(["tune", str(HIERARCHIES / "breakout-v5.yaml"), "--protocol", "paper",
                 "--episodes", "1", "--trials", "1", "--out", str(out)])
    err = capsys.readouterr().err.strip()
    assert code == 2 and "\n" not in err
    assert "is written for frameskip 4 (ALE/Breakout-v5); the paper protocol plays frameskip 1" \
        in err
    assert not out.exists()
