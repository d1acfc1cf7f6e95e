"""published.yaml: every Atari-57 game has the figures the benchmark table needs."""

from __future__ import annotations

from pct_core.binding.envs import known_env_ids
from pct_core.games import atari57_games, published_figure, published_scores


def test_all_57_games_have_random_human_agent57_and_muzero_figures():
    games = atari57_games()
    assert len(games) == 57 and len(set(games)) == 57
    ids = set(known_env_ids())
    for game in games:
        assert f"ALE/{game}-v5" in ids, game  # named as in env ids
        for agent in ("random", "human (Rainbow / Agent57 tables)", "Agent57", "MuZero"):
            figure = published_figure(game, agent)
            assert figure is not None and figure.mean is not None, (game, agent)
            assert figure.protocol_id == "noop_starts" and figure.source, (game, agent)
        assert published_figure(game, "random").mean != published_figure(
            game, "human (Rainbow / Agent57 tables)").mean, game


def test_known_figures_and_their_marks():
    assert published_figure("Skiing", "random").mean == -17098.1
    assert published_figure("Skiing", "human (Rainbow / Agent57 tables)").mean == -4336.9
    assert published_figure("MontezumaRevenge", "Agent57").mean == 9352.01
    dqn = published_figure("SpaceInvaders", "DQN (Nature)")
    assert dqn.mean == 1976 and "mean" in dqn.approx and "rldb" in dqn.note
    assert published_figure("Breakout", "DQN (Nature)").approx == frozenset()  # checked
    assert published_figure("Skiing", "DQN (Nature)") is None  # not one of DQN's 49 games
    dqn_games = {p.game for p in published_scores() if p.agent == "DQN (Nature)"}
    assert len(dqn_games) == 49 and dqn_games <= set(atari57_games())
