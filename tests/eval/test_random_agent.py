"""`pct eval --agent random`: the protocol's action set, the same seeds, the same results format."""

from __future__ import annotations

import csv
import json

from support import HIERARCHIES

from pct_core.binding.envs import make_env
from pct_core.cli import main
from pct_core.evaluation.agents import RandomAgent, agent_kind
from pct_core.evaluation.episode import EpisodePlayer
from pct_core.evaluation.plan import make_random_plan
from pct_core.play.runner import noop_count

PLAYED = ("score", "noops", "frames", "steps", "lives_lost", "end_reason")


def test_the_action_set_is_the_protocols_minimal_or_full_one_and_all_of_it_is_drawn():
    for protocol, count in (("paper", 4), ("machado", 18)):
        plan = make_random_plan("Breakout", protocol)
        env = make_env(agent_kind("random").env_spec(None, plan))
        try:
            picker = agent_kind("random").build(None, env)
            assert isinstance(picker, RandomAgent) and picker.actions == count
            assert len(env.unwrapped.get_action_meanings()) == count
        finally:
            env.close()
        picker.reset(None, seed=3)
        drawn = [picker.act(None) for _ in range(2000)]
        assert set(drawn) == set(range(count))
        picker.reset(None, seed=3)
        assert [picker.act(None) for _ in range(2000)] == drawn  # seeded by the episode seed
        picker.reset(None, seed=4)
        assert [picker.act(None) for _ in range(2000)] != drawn


def test_a_spec_and_its_game_give_the_same_random_plan():
    for protocol in ("paper", "machado"):
        from_spec = make_random_plan(str(HIERARCHIES / "breakout.yaml"), protocol, seed=5)
        from_game = make_random_plan("Breakout", protocol, seed=5)
        from_id = make_random_plan("ALE/Breakout-v5", protocol, seed=5)
        assert from_spec.spec_hash == from_game.spec_hash == from_id.spec_hash
        assert from_spec.identity() == from_game.identity()
    paper = make_random_plan("Breakout", "paper")
    assert paper.env_id == "BreakoutNoFrameskip-v4" and paper.noop_max == 30
    machado = make_random_plan("Breakout", "machado")
    assert machado.env_id == "ALE/Breakout-v5" and machado.noop_max == 0
    assert machado.env_kwargs["repeat_action_probability"] == 0.25


def test_the_same_seed_gives_the_same_episode_on_the_real_emulator():
    plan = make_random_plan("Pong", "machado", max_frames=400)
    first, second = EpisodePlayer(plan, (None, "")), EpisodePlayer(plan, (None, ""))
    try:
        a, b = first.play(0, 11), second.play(0, 11)
        again = first.play(0, 11)  # the same player, after another episode: the same
    finally:
        first.close()
        second.close()
    assert a["status"] == "ok", a
    assert [a[k] for k in PLAYED] == [b[k] for k in PLAYED] == [again[k] for k in PLAYED]


def test_pct_eval_agent_random_writes_a_resumable_results_directory(tmp_path, capsys):
    out = tmp_path / "random"
    args = ["eval", "--agent", "random", "Breakout", "--protocol", "paper", "--episodes", "2",
            "--seed", "3", "--max-frames", "600", "--out", str(out), "--backend", "serial",
            "--no-plot"]
    assert main(args) == 0
    printed = capsys.readouterr().out
    assert "random agent (Breakout): protocol paper, BreakoutNoFrameskip-v4" in printed
    assert "emulator frames in" in printed and "frames/s" in printed
    manifest = json.loads((out / "run.json").read_text())
    assert manifest["agent"] == "random" and manifest["game"] == "Breakout"
    with open(out / "episodes.csv", newline="") as handle:
        rows = list(csv.DictReader(handle))
    assert [int(r["seed"]) for r in rows] == [3, 4]
    assert [int(r["noops"]) for r in rows] == [noop_count(3, 30), noop_count(4, 30)]
    summary = json.loads((out / "summary.json").read_text())
    assert summary["agent"] == "random" and summary["n"] == 2
    # Again, from the spec instead of the game: the same evaluation, nothing played.
    assert main([*args[:3], str(HIERARCHIES / "breakout.yaml"), *args[4:]]) == 0
    assert "2 of 2 episode(s) already finished, 0 to play" in capsys.readouterr().out
    assert main(["report", str(out)]) == 0
    assert "| **random agent** (this run) | paper: BreakoutNoFrameskip-v4" in \
        capsys.readouterr().out


def test_a_results_directory_made_before_agents_existed_is_resumed(tmp_path, capsys):
    out = tmp_path / "old"
    args = ["eval", str(HIERARCHIES / "breakout.yaml"), "--protocol", "paper", "--episodes",
            "1", "--max-frames", "300", "--out", str(out), "--backend", "serial", "--no-plot"]
    assert main(args) == 0
    manifest = json.loads((out / "run.json").read_text())
    del manifest["agent"]  # as pctagent wrote run.json before `--agent`
    (out / "run.json").write_text(json.dumps(manifest))
    capsys.readouterr()
    assert main(args) == 0
    assert "1 of 1 episode(s) already finished" in capsys.readouterr().out
    # But a random agent is another evaluation: refused, in one line.
    assert main(["eval", "--agent", "random", *args[1:]]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith(f"pct eval: error: --out {out}: holds another evaluation") and \
        "agent 'hierarchy' here, 'random' now" in err and "\n" not in err
