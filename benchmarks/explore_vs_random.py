"""`pct explore`'s suggested.yaml beside a uniformly random agent, on several games.

Usage::

    python benchmarks/explore_vs_random.py [GAME ...] [--episodes 5] [--seed 0]
        [--max-frames 10000] [--noop-max 30] [--trial-frames 3000]
        [--out FILE]

For each game (default: the eight of tests/explore/test_whose.py) it runs
``pct explore``'s steps in-process with its default options (3 probe starts,
the scripted run, the trial game that picks suggested.yaml), writes the YAML
and explore.json to ``benchmarks/results/explore/<game>/``, checks it like ``pct validate``
and plays it and a uniformly random agent (``pct eval --agent random``'s, seeded
from each episode's seed) on the same environment settings (the YAML's: frameskip 1, no sticky actions),
episode ``i`` with seed ``seed + i`` and the same no-op start
(``--noop-max``), at most ``--max-frames`` emulator frames an episode, through
:func:`pct_core.play.runner.run_episode`. The table is printed and written as
JSON to ``benchmarks/results/explore-vs-random.json`` (or ``--out``).
"""

from __future__ import annotations

import argparse
import json
import platform
import shutil
import statistics
import sys
import tempfile
from datetime import datetime, timezone
from pathlib import Path

from pct_core.binding.check import load_checked_spec
from pct_core.binding.envs import make_env
from pct_core.evaluation.agents import RandomAgent
from pct_core.explore.analysis import explore
from pct_core.explore.control import judge, run_probes
from pct_core.explore.report import write_report
from pct_core.explore.script import run_script
from pct_core.explore.trial import trial
from pct_core.games import file_stem as game_name
from pct_core.play.agent import Agent
from pct_core.play.runner import run_episode



def summary(results: list) -> dict:
    """Mean, spread and every score of some episodes."""
    scores = [r.score for r in results]
    return {"episodes": len(scores), "mean": statistics.fmean(scores),
            "stdev": statistics.stdev(scores) if len(scores) > 1 else 0.0,
            "median": statistics.median(scores), "min": min(scores), "max": max(scores),
            "mean_frames": statistics.fmean(r.frames for r in results), "scores": scores}

RESULTS = Path(__file__).resolve().parent / "results"
GAMES = ("BreakoutNoFrameskip-v4", "ALE/Pong-v5", "ALE/Kaboom-v5", "ALE/Skiing-v5",
         "ALE/Tennis-v5", "ALE/Freeway-v5", "ALE/Boxing-v5", "ALE/DemonAttack-v5")


def explore_game(env_id: str, trial_frames: int, out: Path) -> dict:
    """Run explore on ``env_id``; its suggested.yaml and explore.json in ``out`` (the report
    and its pictures in a temporary folder); what it named and chose."""
    control = judge(run_probes(env_id))
    exploration = explore(run_script(env_id), control)
    name = f"{game_name(env_id)}-objects"
    with tempfile.TemporaryDirectory() as folder:
        suggestion = write_report(exploration, Path(folder), name,
                                  trial(trial_frames) if trial_frames else None)
        out.mkdir(parents=True, exist_ok=True)
        for kept in ("suggested.yaml", "explore.json"):
            shutil.copy(Path(folder) / kept, out / kept)
    player = exploration.player
    return {"verdict": control.verdict(), "doubtful": control.doubtful,
            "player_colours": [list(c) for c in player.colours()] if player else None,
            "axis": player.axis if player else None, "kind": suggestion.kind,
            "trials": dict(suggestion.trials)}


def play(spec_path: Path, episodes: int, seed: int, noop_max: int, max_frames: int) -> dict:
    checked = load_checked_spec(spec_path)
    env = make_env(checked.spec.env)
    try:
        agents = {"explore": Agent(checked), "random": RandomAgent(env.action_space.n)}
        results: dict[str, list] = {name: [] for name in agents}
        for i in range(episodes):
            for name, agent in agents.items():
                result = run_episode(env, agent, seed + i, noop_max=noop_max,  # type: ignore[arg-type]
                                     max_frames=max_frames)
                results[name].append(result)
                print(f"  {name:7s} seed {seed + i}: score {result.score:g}  frames "
                      f"{result.frames}", flush=True)
    finally:
        env.close()
    return {name: summary(rs) for name, rs in results.items()}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("games", nargs="*", default=list(GAMES))
    parser.add_argument("--episodes", type=int, default=5)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--max-frames", type=int, default=10000)
    parser.add_argument("--noop-max", type=int, default=30)
    parser.add_argument("--trial-frames", type=int, default=3000)
    parser.add_argument("--out", type=Path, default=None)
    args = parser.parse_args(argv)

    rows = {}
    for env_id in args.games:
        game = game_name(env_id)
        print(f"{env_id}: exploring", flush=True)
        found = explore_game(env_id, args.trial_frames, RESULTS / "explore" / game)
        print(f"  {found['verdict']}; suggested: {found['kind']}", flush=True)
        spec = RESULTS / "explore" / game / "suggested.yaml"
        table = play(spec, args.episodes, args.seed, args.noop_max, args.max_frames)
        rows[env_id] = {**found, "agents": table,
                        "above_random": table["explore"]["mean"] > table["random"]["mean"]}

    print(f"\n{args.episodes} episodes from seed {args.seed}, at most {args.max_frames} frames "
          f"each, no-op start up to {args.noop_max}, frameskip 1, no sticky actions:")
    print("| game | player (doubtful?) | suggested | explore mean | random mean | above |")
    print("|---|---|---|---|---|---|")
    for env_id, row in rows.items():
        e, r = row["agents"]["explore"], row["agents"]["random"]
        print(f"| {env_id} | {row['player_colours']} {row['axis']}"
              f"{' (doubtful)' if row['doubtful'] else ''} | {row['kind']} | {e['mean']:.1f} | "
              f"{r['mean']:.1f} | {'yes' if row['above_random'] else 'NO'} |")
    out = args.out or RESULTS / "explore-vs-random.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps({
        "games": rows, "episodes": args.episodes, "seed": args.seed,
        "max_frames": args.max_frames, "noop_max": args.noop_max,
        "trial_frames": args.trial_frames,
        "command": " ".join(["python", "benchmarks/explore_vs_random.py", *(argv or sys.argv[1:])]),
        "python": platform.python_version(),
        "when": datetime.now(timezone.utc).isoformat(timespec="seconds"),
    }, indent=2) + "\n")
    print(f"written to {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
