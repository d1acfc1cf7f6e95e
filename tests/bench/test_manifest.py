"""Manifest problems are one line each: file:line: key: message (allowed: ...), exit code 2."""

from __future__ import annotations

from support import HIERARCHIES

from pct_core.cli import main

BREAKOUT = HIERARCHIES / "breakout.yaml"


def errors(capsys, manifest) -> list[str]:
    assert main(["bench", "--protocol", "paper", "--episodes", "1", "--manifest",
                 str(manifest)]) == 2
    captured = capsys.readouterr()
    assert "Traceback" not in captured.err
    return captured.err.strip().splitlines()


def test_each_problem_is_one_line_with_its_line_and_key(write_yaml, capsys):
    manifest = write_yaml(f"games:\n"
                          f"  Breakout: {{paper: {BREAKOUT}, papr: {BREAKOUT}}}\n"
                          f"  Pong: {{paper: nowhere.yaml}}\n"
                          f"  Kaboom: {BREAKOUT}\n"
                          f"  space invaders: {BREAKOUT}\n"
                          f"  Freeway: []\n"
                          f"extra: 1\n", name="bench.yaml")
    lines = errors(capsys, manifest)
    assert lines == [
        f"{manifest}:2: games.Breakout.papr: unknown protocol (allowed: paper, machado)",
        f"{manifest}:3: games.Pong.paper: no spec file nowhere.yaml (looked for "
        f"{manifest.parent / 'nowhere.yaml'})",
        f"{manifest}:4: games.Kaboom: {BREAKOUT} plays Breakout, not Kaboom",
        f"{manifest}:5: games.'space invaders': a game name as in env ids (letters and digits, "
        "starting with a capital: Breakout, SpaceInvaders)",
        f"{manifest}:6: games.Freeway: must be a spec path or a mapping {{paper: PATH, "
        "machado: PATH}",
        f"{manifest}:7: extra: unknown key (allowed: games)",
    ]


def test_a_manifest_without_games_and_a_missing_manifest(write_yaml, capsys, tmp_path):
    empty = write_yaml("games: {}\n", name="bench.yaml")
    assert errors(capsys, empty) == [
        f"{empty}:1: games: must map game names (as in env ids: Breakout, SpaceInvaders) to a "
        "spec path or to {paper: PATH, machado: PATH}"]
    missing = errors(capsys, tmp_path / "none.yaml")
    assert len(missing) == 1 and str(tmp_path / "none.yaml") in missing[0]


def test_the_shipped_manifest_is_valid_and_names_the_games_by_env_id():
    from pct_core.bench.manifest import load_manifest
    manifest = load_manifest(HIERARCHIES / "bench.yaml")
    for game in manifest.games:
        assert game.specs, game.game
        for spec in game.specs.values():
            assert spec.is_file()


def test_spec_arguments_replace_the_manifest_one_spec_per_game(capsys):
    pong, pong_v5 = str(HIERARCHIES / "pong.yaml"), str(HIERARCHIES / "pong-v5.yaml")
    assert main(["bench", pong, pong_v5, "--protocol", "paper", "--episodes", "1"]) == 2
    assert capsys.readouterr().err.strip() == (
        f"pct bench: error: {pong_v5} and {pong} both play Pong: one spec per game")
    assert main(["bench", pong, "--manifest", str(HIERARCHIES / "bench.yaml"), "--protocol",
                 "paper", "--episodes", "1"]) == 2
    assert capsys.readouterr().err.strip() == (
        "pct bench: error: give SPEC arguments or --manifest, not both")
