"""Protocols, the plan a protocol makes of a spec, statistics and the data files (in process)."""

from __future__ import annotations

import pytest
from eval_support import BREAKOUT
from support import ROOT

from pct_core.errors import UsageError
from pct_core.evaluation.plan import make_plan, spec_hash
from pct_core.evaluation.protocols import PROTOCOLS, protocol_env
from pct_core.evaluation.stats import bootstrap_ci, summarize
from pct_core.evaluation.store import Episode
from pct_core.games import game_facts, published_for, published_scores
from pct_core.games import game_of
from pct_core.spec.load import load_spec
from pct_core.spec.model import EnvKwargs, EnvSpec


@pytest.mark.parametrize("env_id, game", [
    ("BreakoutNoFrameskip-v4", "Breakout"), ("ALE/Breakout-v5", "Breakout"),
    ("PongNoFrameskip-v4", "Pong"), ("ALE/Pong-v5", "Pong"), ("Breakout-v4", "Breakout"),
    ("BreakoutDeterministic-v4", "Breakout"), ("ALE/MontezumaRevenge-v5", "MontezumaRevenge"),
])
def test_the_game_is_derived_from_the_env_id(env_id, game):
    assert game_of(env_id) == game


def test_an_env_id_without_a_game_is_a_usage_error():
    with pytest.raises(UsageError, match="cannot tell the game from env id 'CartPole'"):
        game_of("CartPole")


def spec_with_env(env: EnvSpec):
    spec = load_spec(BREAKOUT).spec
    return spec.model_copy(update={"env": env})


@pytest.mark.parametrize("source", [
    EnvSpec(id="ALE/Breakout-v5", kwargs=EnvKwargs(obs_type="grayscale", frameskip=4)),
    EnvSpec(id="BreakoutNoFrameskip-v4", kwargs=EnvKwargs(obs_type="grayscale",
                                                          repeat_action_probability=0.5)),
])
def test_protocols_set_the_environment_and_keep_the_observation_type(source):
    spec = spec_with_env(source)
    paper = protocol_env(spec, PROTOCOLS["paper"])
    assert paper.id == "BreakoutNoFrameskip-v4"
    assert paper.kwargs.model_dump(exclude_none=True) == {
        "obs_type": "grayscale", "frameskip": 1, "repeat_action_probability": 0.0,
        "full_action_space": False, "max_num_frames_per_episode": 108_000}
    machado = protocol_env(spec, PROTOCOLS["machado"])
    assert machado.id == "ALE/Breakout-v5"
    assert machado.kwargs.model_dump(exclude_none=True) == {
        "obs_type": "grayscale", "frameskip": 4, "repeat_action_probability": 0.25,
        "full_action_space": True, "max_num_frames_per_episode": 108_000}
    assert protocol_env(spec, PROTOCOLS["spec"]) == source


def test_a_game_without_a_v4_id_plays_the_paper_protocol_on_v5():
    spec = spec_with_env(EnvSpec(id="ALE/Kaboom-v5"))
    env = protocol_env(spec, PROTOCOLS["paper"])
    assert env.id == "ALE/Kaboom-v5" and env.kwargs.frameskip == 1
    assert env.kwargs.repeat_action_probability == 0.0


def test_the_perceiver_is_built_for_the_protocols_env():
    paper, checked = make_plan(str(BREAKOUT), "paper")
    assert checked.env_info.frameskip == 1 and len(checked.env_info.action_meanings) == 4
    assert paper.noop_max == 30 and paper.env_id == "BreakoutNoFrameskip-v4"
    machado, checked = make_plan(str(BREAKOUT), "machado")
    assert checked.env_info.frameskip == 4 and len(checked.env_info.action_meanings) == 18
    assert checked.env_info.env_id == "ALE/Breakout-v5" and machado.noop_max == 0
    spec_plan, _ = make_plan(str(BREAKOUT), "spec", seed=9)
    assert spec_plan.seed == 9 and spec_plan.env_id == load_spec(BREAKOUT).spec.env.id
    assert len({paper.spec_hash, machado.spec_hash, spec_plan.spec_hash}) == 3


def test_the_spec_hash_ignores_names_descriptions_and_run_defaults():
    plan, _ = make_plan(str(BREAKOUT), "paper")
    data = dict(plan.spec_data, name="other", description="edited",
                run={"episodes": 9, "seed": 3})
    data["units"] = {k: dict(v, description="new words") for k, v in data["units"].items()}
    assert spec_hash(data) == plan.spec_hash
    data["actuator"] = dict(data["actuator"], dead_band=data["actuator"]["dead_band"] + 0.25)
    assert spec_hash(data) != plan.spec_hash


def test_the_replay_spec_plays_the_same_plan(tmp_path):
    plan, _ = make_plan(str(BREAKOUT), "machado", seed=4, max_frames=600)
    replay = tmp_path / "spec.yaml"
    replay.write_text(plan.spec_yaml(10))
    again, _ = make_plan(str(replay), "spec")
    assert again.spec_hash == plan.spec_hash
    assert (again.seed, again.noop_max, again.max_frames) == (4, 0, 600)


def episode(index: int, score: float | None, status: str = "ok") -> Episode:
    ok = status == "ok"
    return Episode(index, index, status, score, 0 if ok else None, 100 if ok else None,
                   100 if ok else None, 0 if ok else None, ok and index % 2 == 0 or None,
                   False if ok else None, 0.1, "" if ok else "boom", "h", "", "", None)


def test_summary_statistics():
    episodes = [episode(0, 864.0), episode(1, 400.0), episode(2, 864.0), episode(3, 2.0),
                episode(4, None, "error")]
    s = summarize(episodes, "Breakout")
    assert s["n"] == 4 and s["errors"] == 1 and s["error_episodes"] == [4]
    assert s["mean"] == pytest.approx(532.5) and s["median"] == pytest.approx(632.0)
    assert (s["min"], s["max"]) == (2.0, 864.0)
    assert s["std"] == pytest.approx(415.84, abs=0.01)  # sample std (ddof 1)
    assert s["perfect_games"] == 2 and s["perfect_fraction"] == 0.5
    assert s["ci95"][0] < s["mean"] < s["ci95"][1]
    unknown = summarize(episodes, "Kaboom")
    assert unknown["perfect_score"] is None and unknown["perfect_fraction"] is None
    assert summarize([], "Pong")["mean"] is None


def test_the_bootstrap_interval_is_deterministic_and_sensible():
    scores = [float(x) for x in range(100)]
    low, high = bootstrap_ci(scores)
    assert (low, high) == bootstrap_ci(scores)
    assert 43 < low < 49.5 < high < 56
    assert bootstrap_ci([5.0]) == (5.0, 5.0)


def test_game_facts():
    assert game_facts("Breakout").max_score == 864
    assert game_facts("Pong").max_score == 21
    assert game_facts("Kaboom").max_score is None


def test_every_published_figure_is_cited_with_a_protocol():
    agents = {p.agent for p in published_scores()}
    for needed in ("random", "DQN (Nature)", "Rainbow", "Ape-X DQN", "R2D2", "Agent57",
                   "MuZero", "PCT agent (the paper)"):
        assert needed in agents
    assert any(a.startswith("human") for a in agents)
    for p in published_scores():
        assert p.source and p.protocol and p.training_frames
        assert p.mean is not None or p.max is not None or p.mean_range is not None
        assert p.protocol_id in ("noop_starts", "sticky_actions", "pct_paper", "none")
    for game in ("Breakout", "Pong"):
        by_agent = {p.agent: p for p in published_for(game)}
        assert by_agent["DQN (Nature)"].training_frames == "50M"
        assert "approx" not in by_agent["DQN (Nature)"].approx
        assert by_agent["MuZero"].approx and by_agent["MuZero"].training_frames_approx
    assert {p.agent: p for p in published_for("Breakout")}["DQN (Nature)"].mean == 401.2


def test_the_data_files_are_package_data():
    pyproject = (ROOT / "pyproject.toml").read_text()
    assert 'pct_core = ["data/*.yaml"' in pyproject
