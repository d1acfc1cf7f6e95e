"""`pct explore` on the real emulator: it names the player and measures its per-frame response.

The known values (docs/new-game.md, the table under "Explore the game") were read off the games'
frames: Breakout's paddle is red (200, 72, 72) on rows 189-192 and moves about 6 px per frame
at frameskip 1; Pong's paddle is green (92, 186, 92) on columns 140-143 and RIGHT moves it UP
(-y), about 5.5 px per frame averaged over its every-other-frame moves; Kaboom!'s buckets are
striped (blue 84, 92, 214 among their colours) on rows 148-187, about 5.5 px per frame.
"""

from __future__ import annotations

import json

import pytest
from support import pct_inprocess

from pct_core.explore.analysis import explore
from pct_core.explore.script import run_script

KNOWN = {
    # env id: (a player colour, axis, (rows or columns across the axis), +direction action,
    #          -direction action, top px/frame range)
    "BreakoutNoFrameskip-v4": ((200, 72, 72), "x", "rows", (189, 192), "RIGHT", "LEFT", (5.0, 6.5)),
    "ALE/Pong-v5": ((92, 186, 92), "y", "columns", (140, 143), "LEFT", "RIGHT", (4.5, 6.5)),
    "ALE/Kaboom-v5": ((84, 92, 214), "x", "rows", (148, 187), "RIGHT", "LEFT", (4.5, 6.5)),
}


@pytest.fixture(scope="module", params=sorted(KNOWN))
def explored(request):
    return request.param, explore(run_script(request.param))


def test_explore_names_the_player_and_its_axis(explored):
    env_id, exploration = explored
    colour, axis, side, span, *_ = KNOWN[env_id]
    player = exploration.player
    assert player is not None
    assert colour in player.colours()
    assert player.axis == axis
    assert (player.rows() if side == "rows" else player.columns()) == span


def test_explore_measures_the_response_to_each_direction(explored):
    env_id, exploration = explored
    *_, plus, minus, (low, high) = KNOWN[env_id]
    player = exploration.player
    assert player.action_for(+1) == plus and player.action_for(-1) == minus
    assert low <= player.speed() <= high
    for response in player.responses:
        assert response.onset_lag <= 5  # the player answers within a few frames
        assert len(response.per_frame) == 12 + 24


def test_explore_finds_what_moves_by_itself():
    exploration = explore(run_script("BreakoutNoFrameskip-v4"))
    balls = [m for m in exploration.movers if m.track.size() == (2, 4)]
    assert balls and balls[0].appeared_after == "FIRE"  # FIRE launches the ball


def test_pct_explore_writes_a_report_and_a_yaml_that_validates(tmp_path):
    out = tmp_path / "breakout"
    result = pct_inprocess("explore", "BreakoutNoFrameskip-v4", "--out", str(out))
    assert result.returncode == 0, result.stderr
    assert "player: colours [[200, 72, 72]], rows 189-192, moves along x" in result.stdout
    report = (out / "report.md").read_text()
    assert "## The player" in report and "| RIGHT | +1 |" in report
    assert list(out.glob("frame-*.png"))
    data = json.loads((out / "explore.json").read_text())
    assert data["player"]["axis"] == "x" and data["suggestion"]["launch"] == "FIRE"
    validate = pct_inprocess("validate", str(out / "suggested.yaml"))
    assert validate.returncode == 0, validate.stderr


def test_pct_explore_rejects_an_unknown_env_in_one_line(tmp_path):
    result = pct_inprocess("explore", "ALE/NoSuchGame-v5", "--out", str(tmp_path / "x"))
    assert result.returncode == 2
    assert len(result.stderr.strip().splitlines()) == 1 and "unknown environment id" in result.stderr
    assert not (tmp_path / "x").exists()  # refused before --out is made


def test_pct_explore_rejects_a_bad_option_value_in_one_line(tmp_path):
    result = pct_inprocess("explore", "ALE/Kaboom-v5", "--press", "0", "--out", str(tmp_path / "x"))
    assert result.returncode == 2
    assert len(result.stderr.strip().splitlines()) == 1 and "expected a whole number from 1 to 500, got 0" in result.stderr
    assert not (tmp_path / "x").exists()


def test_an_earlier_report_is_kept_unless_force(tmp_path, capsys):
    """Issue 25 (4): `--out DIR` replaced an existing report without asking; `--out ''` wrote
    into the current directory. In-process, refused before anything is played."""
    from pct_core.cli import main

    out = tmp_path / "mine"
    out.mkdir()
    (out / "report.md").write_text("my notes", encoding="utf-8")
    assert main(["explore", "ALE/Kaboom-v5", "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err == [f"pct explore: error: --out {out}: holds an earlier report (report.md); "
                   "choose another --out, or --force to replace it"]
    assert (out / "report.md").read_text(encoding="utf-8") == "my notes"
    assert main(["explore", "ALE/Kaboom-v5", "--out", ""]) == 2
    assert "--out '': give a directory name" in capsys.readouterr().err
