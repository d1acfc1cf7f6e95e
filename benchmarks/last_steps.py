"""How much Breakout's last presses before contact could give: every plan, replayed from the game.

Usage::

    python benchmarks/last_steps.py benchmarks/sticky15r6/round5.yaml --seeds 100-103 --reps 6
    python benchmarks/last_steps.py hierarchies/breakout-v5.yaml --seeds 100-103 --json out.json

Plays SPEC's episodes (seed S is what ``pct run SPEC --seed S`` plays, until the first replay
changes the emulator's random state). At the first step of each descent with
``steps_to_landing`` below ``--horizon`` (2) the emulator state is cloned, and every plan of
``--horizon`` presses (NOOP, RIGHT, LEFT each step) is played ``--reps`` times from it, then
NOOP until the ball is returned or the life is lost. The sticky-action RNG is not restored,
so the replays differ in their sticky frames. The game is then restored and the agent plays
on; its own outcome for that arrival is counted too.

Printed: the share of arrivals the tree lost as it played; the share its own presses lose when
replayed; and the share the best plan loses, chosen on the first half of the replays and
scored on the second half (so that luck in the choice does not count). RAM is the oracle here
(ball y: RAM[101] + 9, lives), in a benchmark only; the agent perceives pixels.
"""

from __future__ import annotations

import argparse
import itertools
import json
import statistics
import sys
from pathlib import Path

from breakout_losses import seeds_arg  # the benchmarks' seed ranges, one parser

from pct_core.control.agent import Agent
from pct_core.play.envs import make_env
from pct_core.spec.check import load_checked_spec

RETURN_BELOW_Y = 160
"""A ball that turns up below this RAM row was returned by the paddle."""


def ball_y(ale) -> int:
    return int(ale.getRAM()[101]) + 9


def outcome(env, ale, lives: int, actions: tuple[int, ...], noop: int, after: int = 12) -> int:
    """1 if the ball is returned while ``actions`` then NOOP are played, 0 if a life is lost."""
    last = ball_y(ale)
    for action in (*actions, *([noop] * after)):
        env.step(action)
        if ale.lives() < lives or ale.game_over():
            return 0
        y = ball_y(ale)
        if y < last and last > RETURN_BELOW_Y:
            return 1
        last = y
    return 1


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("spec")
    parser.add_argument("--seeds", type=seeds_arg, default=seeds_arg("100-103"))
    parser.add_argument("--reps", type=int, default=6, help="replays of each plan (even)")
    parser.add_argument("--horizon", type=int, default=2, help="presses in a plan")
    parser.add_argument("--json", type=Path, help="also write every arrival here")
    args = parser.parse_args(argv)
    if args.reps < 2 or args.reps % 2:
        parser.error(f"--reps must be even and at least 2, got {args.reps}")

    checked = load_checked_spec(args.spec)
    env = make_env(checked.spec.env)
    ale = env.unwrapped.ale
    meanings = env.unwrapped.get_action_meanings()
    press = {meanings.index(m): m[0] for m in ("NOOP", "RIGHT", "LEFT")}  # N, R, L
    noop = meanings.index("NOOP")
    plans = list(itertools.product(press, repeat=args.horizon))
    agent = Agent(checked)
    arrivals = []
    for seed in args.seeds:
        frame, _ = env.reset(seed=seed)
        agent.reset(frame, seed)
        lives, pending, done = ale.lives(), None, False
        while not done:
            action = agent.act(frame)
            s = agent.signals
            if (pending is None and s["ball_descending"] == 1.0 and s["ball_present"] == 1.0
                    and s["steps_to_landing"] < args.horizon):
                state = ale.cloneState()
                replays = {}
                for plan in plans:
                    name = "".join(press[a] for a in plan)
                    replays[name] = []
                    for _ in range(args.reps):
                        ale.restoreState(state)
                        replays[name].append(outcome(env, ale, lives, plan, noop, after=12))
                ale.restoreState(state)
                pending = {"seed": seed, "replays": replays, "own": ""}
            if pending is not None and len(pending["own"]) < args.horizon:
                pending["own"] += press.get(action, "N")
            last = ball_y(ale)
            frame, _, terminated, truncated, _ = env.step(action)
            done = terminated or truncated
            if pending is not None:
                lost = ale.lives() < lives or terminated
                if lost or (ball_y(ale) < last and last > RETURN_BELOW_Y):
                    pending["returned"] = 0 if lost else 1
                    arrivals.append(pending)
                    pending = None
            lives = ale.lives()
        mine = [a["returned"] for a in arrivals if a["seed"] == seed]
        print(f"seed {seed}: {len(mine)} arrivals, {mine.count(0)} lost", flush=True)
    env.close()

    half = args.reps // 2
    lost_in_play = statistics.mean(1 - a["returned"] for a in arrivals)
    own = [a for a in arrivals if len(a["own"]) == args.horizon]
    own_lost = statistics.mean(1 - statistics.mean(a["replays"][a["own"]]) for a in own)
    best_lost = statistics.mean(
        1 - statistics.mean(a["replays"][max(a["replays"],
                                             key=lambda p: sum(a["replays"][p][:half]))][half:])
        for a in arrivals)
    print(f"{len(arrivals)} arrivals: lost in play {lost_in_play:.2%}; own presses replayed "
          f"{own_lost:.2%} ({len(own)} arrivals); best plan (chosen on {half} replays, scored "
          f"on the other {half}) {best_lost:.2%}")
    if args.json:
        args.json.write_text(json.dumps(arrivals) + "\n", encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())
