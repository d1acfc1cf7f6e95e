"""Where the frames of a Pong game go, return by return (RAM as an oracle for analysis only).

Usage::

    python benchmarks/sticky15r5/rallies.py SPEC --seeds 100-105 --json out.json

Plays episodes as ``pct eval SPEC --protocol machado --seed 0`` plays them (episode i is seed i),
logging after every emulator frame the ball, both paddles (RAM[49] - 49, RAM[54] - 14, our top
RAM[51] - 13, opponent top RAM[50] - 15) and the reward. Reports per game: serve waits (point
to the next ball), rally frames, returns per point, and for each of our returns its outgoing
vertical speed, the contact offset, the opponent's lag (its top - (ball top - 1)) at our
contact and whether the opponent returned it.
"""

from __future__ import annotations

import argparse
import bisect
import collections
import json
import statistics
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from breakout_losses import seeds_arg  # noqa: E402

from pct_core.control.agent import Agent  # noqa: E402
from pct_core.evaluation.plan import make_plan  # noqa: E402
from pct_core.play.envs import make_env  # noqa: E402
from pct_core.play.runner import run_episode  # noqa: E402


class FrameLog:
    def __init__(self, ale, frames):
        self._ale, self._frames = ale, frames

    def act(self, action, strength=1.0):
        reward = self._ale.act(action, strength)
        ram = self._ale.getRAM()
        self._frames.append((self._ale.getEpisodeFrameNumber(), int(ram[49]) - 49,
                             int(ram[54]) - 14, int(ram[51]) - 13, int(ram[50]) - 15, reward))
        return reward

    def __getattr__(self, name):
        return getattr(self._ale, name)


def analyse(frames, units):
    """Points and returns of one game. ``units``: frame -> dict of unit outputs at that step."""
    ustarts = sorted(units)

    def unit_at(f):
        i = bisect.bisect_right(ustarts, f) - 1
        return units[ustarts[max(i, 0)]] if ustarts else {}

    points, returns = [], []
    start, last_vx, cur = None, 0, []
    last_end = 0
    for k in range(1, len(frames)):
        f, bx, by, top, otop, reward = frames[k]
        pf, pbx, pby, ptop, potop, _ = frames[k - 1]
        if start is None and 0 <= bx <= 160 and 0 <= pbx <= 160 and by > 0:
            start = f
        vx = bx - pbx
        if 0 < abs(vx) < 5:
            if last_vx > 0 > vx and pbx > 100:  # our return at the previous frame
                later = frames[k:k + 12]
                vy = (later[-1][2] - later[0][2]) / max(1, later[-1][0] - later[0][0])
                u = unit_at(pf - 8)
                cur.append({"frame": pf, "vy": round(vy), "offset": pby - ptop, "ball_y": pby,
                            "opp_lag": potop - (pby - 1), "shot": u.get("shot", 0.0),
                            "urgency": u.get("urgency", 0.0), "returned": None})
            elif last_vx < 0 < vx and pbx < 60 and cur:  # the opponent returned it
                cur[-1]["returned"] = True
                cur[-1]["opp_return_frame"] = pf
            last_vx = vx
        if reward:
            if cur and reward > 0:
                cur[-1]["returned"] = False
            points.append({"start": start, "end": f, "wait": (start - last_end) if start else None,
                           "won": reward > 0, "returns": cur})
            returns.extend(cur)
            last_end = f
            start, last_vx, cur = None, 0, []
    return points


def main(argv=None):
    parser = argparse.ArgumentParser()
    parser.add_argument("spec")
    parser.add_argument("--seeds", type=seeds_arg, default=seeds_arg("100-105"))
    parser.add_argument("--protocol", default="machado")
    parser.add_argument("--json", type=Path)
    args = parser.parse_args(argv)
    plan, checked = make_plan(args.spec, args.protocol, seed=0)
    env = make_env(checked.spec.env)
    agent = Agent(checked)
    ale = env.unwrapped.ale
    fs = checked.env_info.frameskip
    games = []
    for seed in args.seeds:
        frames, units = [], {}
        env.unwrapped.ale = FrameLog(ale, frames)

        def observe(step, frame, action, reward, info, ag, units=units):
            us = ag.hierarchy.units
            units[info["episode_frame_number"] - fs] = {
                n: us[n].output for n in ("shot", "urgency") if n in us}

        result = run_episode(env, agent, seed, noop_max=plan.noop_max,
                             max_frames=plan.max_frames, observer=observe)
        if result.frozen:
            frames = [e for e in frames if e[0] <= result.frames - fs]
        points = analyse(frames, units)
        won = [p for p in points if p["won"]]
        waits = [p["wait"] for p in points if p["wait"] is not None]
        rally = [p["end"] - p["start"] for p in points if p["start"] is not None]
        print(f"seed {seed}: score {result.score:g} frames {result.frames} {result.end_reason} "
              f"won {len(won)} lost {len(points) - len(won)}  wait sum {sum(waits)} "
              f"(mean {statistics.mean(waits):.0f})  rally sum {sum(rally)} "
              f"returns/point {statistics.mean(len(p['returns']) for p in points):.1f}",
              flush=True)
        games.append({"seed": seed, "score": result.score, "frames": result.frames,
                      "end_reason": result.end_reason, "points": points})
    env.unwrapped.ale = ale
    env.close()
    rets = [r for g in games for p in g["points"] for r in p["returns"]]
    by_vy = collections.defaultdict(lambda: [0, 0])
    for r in rets:
        if r["returned"] is not None:
            by_vy[r["vy"]][0 if r["returned"] else 1] += 1
    print("our returns by outgoing vy: returned / won")
    for vy in sorted(by_vy):
        a, b = by_vy[vy]
        print(f"  vy {vy:+d}: {a} / {b}  (win rate {b / max(1, a + b):.2f})")
    if args.json:
        args.json.write_text(json.dumps(games) + "\n", encoding="utf-8")


if __name__ == "__main__":
    sys.exit(main())
