"""How each Pong point was won or lost, and how many frames it took (RAM as an oracle only).

Usage::

    python benchmarks/pong_points.py hierarchies/pong-v5.yaml --seeds 0-9
    python benchmarks/pong_points.py hierarchies/pong-v5.yaml --seeds 0-9 --json out.json

Plays the episodes exactly as ``pct eval SPEC --protocol PROTOCOL --seed 0`` plays episodes
``--seeds`` (default protocol ``machado``; episode i of such an eval is seed i) and reads, after
every emulator frame, the ball and both paddles from the game's RAM (an independent oracle: the
agent perceives pixels; addresses in /work/shared/ANCHORS.md: ball x RAM[49] - 49, ball y
RAM[54] - 14, our paddle's top RAM[51] - 13). The frames are observed by wrapping the
emulator's ``act`` (the environment's own frame loop and sticky actions are unchanged), so the
same seed plays the same game as ``pct eval``.

Per point: the frames from the serve to the point, our returns in it and, for a point won,
the vertical speed (px/frame) our last return sent the ball away with. A point lost is
classified at the frame the ball crossed our paddle's column, by the contact offset (ball top
- paddle top; our paddle meets the ball for offsets -3 .. 15):

* **edge shot, just missed** / **safe shot, just missed** - the ball passed within 4 px of the
  paddle's end while the ``shot`` unit's choice was an edge shot (not 0) / the safe shot;
* **paddle far** - it passed more than 4 px beyond the paddle's end;
* ``moving`` is added when the paddle had moved in the last 4 frames before the crossing.
"""

from __future__ import annotations

import argparse
import bisect
import collections
import json
import statistics
import sys
from pathlib import Path

from breakout_losses import seeds_arg

from pct_core.control.agent import Agent
from pct_core.evaluation.plan import make_plan
from pct_core.play.envs import make_env
from pct_core.play.runner import run_episode

HIT_RANGE = (-3, 15)
"""Contact offsets (ball top - paddle top, RAM rows) at which our paddle meets the ball."""
NEAR_MISS = 4
SHOT_UNIT = "shot"


class FrameLog:
    """Stands in for the emulator: passes every call on, records the RAM after each frame."""

    def __init__(self, ale, frames: list[tuple[int, int, int, int, float]]) -> None:
        self._ale, self._frames = ale, frames

    def act(self, action, strength=1.0):
        reward = self._ale.act(action, strength)
        ram = self._ale.getRAM()
        self._frames.append((self._ale.getEpisodeFrameNumber(), int(ram[49]) - 49,
                             int(ram[54]) - 14, int(ram[51]) - 13, reward))
        return reward

    def __getattr__(self, name):
        return getattr(self._ale, name)


def points_of(frames: list[tuple[int, int, int, int, float]],
              shots: dict[int, float]) -> list[dict]:
    """Split an episode's frames into points; ``shots``: step start frame -> shot unit output."""
    starts = sorted(shots)

    def shot_at(frame: int) -> float:
        i = bisect.bisect_right(starts, frame) - 1
        return shots[starts[max(i, 0)]] if starts else 0.0

    points: list[dict] = []
    start, returns, last_vx, crossing = None, [], 0, None
    for k in range(1, len(frames)):
        f, bx, by, top, reward = frames[k]
        pf, pbx, pby, ptop, _ = frames[k - 1]
        if start is None and 0 <= bx <= 160 and 0 <= pbx <= 160 and by > 0:
            start = f
        vx = bx - pbx
        if 0 < abs(vx) < 5:
            if last_vx > 0 > vx and pbx > 100:  # our return, at the previous frame
                later = frames[k:k + 12]
                vy = (later[-1][2] - later[0][2]) / max(1, later[-1][0] - later[0][0])
                returns.append(round(vy))
            last_vx = vx
        if 137 <= bx <= 141:
            moved = any(e[3] != top for e in frames[max(0, k - 4):k])
            crossing = (f, by - top, moved)
        if reward:
            point = {"start": start, "end": f, "won": reward > 0, "returns": len(returns),
                     "last_vy": returns[-1] if returns else None}
            if reward < 0 and crossing is not None:
                cf, offset, moved = crossing
                beyond = max(HIT_RANGE[0] - offset, offset - HIT_RANGE[1])
                if beyond > NEAR_MISS:
                    cause = "paddle far"
                elif shot_at(cf - 4):
                    cause = "edge shot, just missed"
                else:
                    cause = "safe shot, just missed"
                point.update(offset=offset, cause=cause + (", moving" if moved else ""))
            points.append(point)
            start, returns, last_vx, crossing = None, [], 0, None
    return points


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("spec")
    parser.add_argument("--seeds", type=seeds_arg, default=seeds_arg("0-9"))
    parser.add_argument("--protocol", default="machado")
    parser.add_argument("--json", type=Path, help="also write every episode and point here")
    args = parser.parse_args(argv)

    plan, checked = make_plan(args.spec, args.protocol, seed=0)
    env = make_env(checked.spec.env)
    agent = Agent(checked)
    ale = env.unwrapped.ale
    episodes, causes = [], collections.Counter()
    for seed in args.seeds:
        frames: list = []
        shots: dict[int, float] = {}
        env.unwrapped.ale = FrameLog(ale, frames)

        def observe(step, frame, action, reward, info, ag, shots=shots):
            unit = ag.hierarchy.units.get(SHOT_UNIT)
            shots[info["episode_frame_number"] - checked.env_info.frameskip] = (
                unit.output if unit is not None else 0.0)

        result = run_episode(env, agent, seed, noop_max=plan.noop_max,
                             max_frames=plan.max_frames, observer=observe)
        if result.frozen:  # the freezing step's reward is not the game's (pct_core.play.freeze)
            frames = [e for e in frames if e[0] <= result.frames - checked.env_info.frameskip]
        points = points_of(frames, shots)
        won = [p for p in points if p["won"]]
        lost = [p for p in points if not p["won"]]
        causes.update(p.get("cause", "unknown") for p in lost)
        episodes.append({"seed": seed, "score": result.score, "frames": result.frames,
                         "end_reason": result.end_reason, "points": points})
        print(f"seed {seed}: score {result.score:g}  frames {result.frames}  "
              f"{result.end_reason}  won {len(won)}  lost {len(lost)}", flush=True)
        for p in lost:
            print(f"    lost at frame {p['end']:6d}  offset {p.get('offset')}  "
                  f"{p.get('cause', 'unknown')}", flush=True)
    env.unwrapped.ale = ale
    env.close()
    every = [p for e in episodes for p in e["points"]]
    won = [p for p in every if p["won"]]
    scores = [e["score"] for e in episodes]
    timed = [p["end"] - p["start"] for p in every if p["start"] is not None]
    print(f"{len(scores)} episode(s): mean {statistics.mean(scores):.2f}  median "
          f"{statistics.median(scores):g}  min {min(scores):g}  max {max(scores):g}  frozen "
          f"{sum(e['end_reason'] == 'frozen' for e in episodes)}")
    print(f"points: won {len(won)}, lost {len(every) - len(won)}; frames per point (serve to "
          f"point) mean {statistics.mean(timed):.0f}, median {statistics.median(timed):.0f}; "
          f"our returns per point won mean {statistics.mean(p['returns'] for p in won):.1f}")
    print("points won by our last return's vertical speed (px/frame):",
          ", ".join(f"{v} {n}" for v, n in sorted(
              collections.Counter(p["last_vy"] for p in won).items(), key=str)))
    print("points lost by cause:", ", ".join(f"{c} {n}" for c, n in causes.most_common()))
    if args.json:
        args.json.write_text(json.dumps(episodes, indent=1) + "\n", encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())
