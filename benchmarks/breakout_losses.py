"""How each Breakout life was lost: scores plus a one-line cause per lost life.

Usage::

    python benchmarks/breakout_losses.py hierarchies/breakout.yaml --seeds 0-29 --noop-max 30
    python benchmarks/breakout_losses.py hierarchies/breakout-v5.yaml --seeds 0-29 --json out.json

Plays the episodes in this process exactly as ``pct run SPEC --seed S --noop-max K`` does (the
same seed gives the same score, and ``pct eval`` episode i with ``--seed 0`` is seed i) and
keeps the last 80 steps of signals. When the lives counter drops, the life is classified from
the perceiver's own signals (no RAM):

* **drop** - the loop breaker let the ball go (the ``aim`` unit's output, the contact offset,
  ``|aim| >= 10``);
* **prediction error** - 10 steps before, the predicted landing point was more than 8 px from
  where the ball really crossed the paddle's row (a bounce off bricks, a speed-up, a misread
  velocity);
* **paddle too late** - the paddle was more than 6 px beyond its catch range (half its width
  plus the ball) at the last sight of the ball above the paddle;
* **paddle at the edge** - the prediction was right and the paddle near, but not near enough;
  ``pressing`` when it was still being moved at the moment of contact.

Also printed per episode: the frame at which 432 (one wall) and 864 (both) were reached, and the
paddle contacts (the ball turning up below row 160) and points after 432, whose ratio says how
much each return scores once the first wall is gone. Every arrival of the ball at the paddle
(returned or lost) is also tallied by the presses of its last three steps (``at rest``: none;
``alternating``: the last two reversed; ``just stopped``: a press, then none; ``settled``: one
press, then two without; ``other pressing``), with the share lost in each class. Each loss also records the life it ended
(1-5), the paddle width and the ball's vertical speed (px per frame) when it was last seen, the
contacts and points of that life; the summary counts the causes by paddle width, by speed and
by life (with the share of balls lost in each life).
"""

from __future__ import annotations

import argparse
import collections
import json
import statistics
import sys
from pathlib import Path

from pct_core.control.agent import Agent
from pct_core.play.envs import make_env
from pct_core.play.runner import run_episode
from pct_core.spec.check import load_checked_spec

KEYS = ("paddle_x", "paddle_width", "ball_x", "ball_y", "ball_vx", "ball_vy", "landing_x",
        "ball_present", "steps_since_brick", "bricks_remaining")
AIM_UNIT = "aim"
"""The unit whose output is the contact offset (hierarchies/breakout.yaml); 0 without one."""
LANDING_Y = 187.5
CONTACT_BELOW_Y = 160.0
"""A ball turning from down to up below this centre y was returned by the paddle."""


def seeds_arg(text: str) -> list[int]:
    """``0-29`` or ``1,4,5``."""
    if "-" in text:
        low, high = text.split("-")
        return list(range(int(low), int(high) + 1))
    return [int(s) for s in text.split(",")]


def crossing(signals: dict[str, float]) -> float:
    """Where the ball crosses the paddle's row, extrapolated straight from ``signals``."""
    if signals["ball_vy"] <= 0:
        return signals["ball_x"]
    return signals["ball_x"] + (signals["ball_vx"] / signals["ball_vy"]) * (
        LANDING_Y - signals["ball_y"])


def classify(rows: list[tuple[int, int, dict[str, float]]], quiet_actions: set[int]) -> str:
    """The cause of a lost life from the last steps (step, action, signals) before it."""
    seen = [r for r in rows if r[2]["ball_present"] == 1.0]
    if not seen:
        return "unknown (ball not seen)"
    last = seen[-1][2]
    if abs(last["contact_offset"]) >= 10:
        return "drop"
    near = [r for r in seen if r[2]["ball_y"] >= 170] or seen[-1:]
    n = near[-1][2]
    cross = crossing(n)
    early = [r for r in seen if r[0] <= seen[-1][0] - 10]
    predicted = early[-1][2]["landing_x"] if early else last["landing_x"]
    if abs(predicted - cross) > 8:
        return "prediction error"
    gap = cross - n["paddle_x"]
    reach = n["paddle_width"] / 2 + 1
    if abs(gap) > reach + 6:
        return "paddle too late"
    k = rows.index(near[-1])
    pressing = any(r[1] not in quiet_actions for r in rows[max(0, k - 1):k + 2])
    return "paddle at the edge, " + ("pressing" if pressing else "at rest")


def press_pattern(actions: list[int], quiet: set[int], right: int) -> str:
    """The class of the presses of an arrival's last three steps (oldest first)."""
    letters = "".join("N" if a in quiet else ("R" if a == right else "L") for a in actions)
    letters = letters.rjust(3, "N")
    if letters == "NNN":
        return "at rest"
    if letters[1:] in ("RL", "LR"):
        return "alternating"
    if letters[1:] == "NN":
        return "settled"
    if letters[2] == "N":
        return "just stopped"
    return "other pressing"


PATTERNS = ("at rest", "settled", "just stopped", "alternating", "other pressing")


def summarise(episodes: list[dict]) -> None:
    """Losses by paddle width and ball speed; points per contact after the first wall."""
    losses = [loss for e in episodes for loss in e["losses"]]
    for key, label in (("paddle_width", "paddle"), ("ball_speed", "ball vy px/frame (rounded)"),
                       ("life", "life")):
        groups = collections.defaultdict(list)
        for loss in losses:
            groups[loss[key]].append(loss)
        for value in sorted(groups):
            group = groups[value]
            rate = ""
            if key == "life":  # a life's contacts are all played in that life
                contacts = sum(loss["contacts"] for loss in group)
                rate = (f", {contacts} contacts ({len(group) / max(1, contacts + len(group)):.1%}"
                        " of balls lost)")
            print(f"  {label} {value:g}: {len(group)} lost{rate}, causes "
                  + ", ".join(f"{c} {n}" for c, n in
                              collections.Counter(x["cause"] for x in group).most_common()))
    arrivals: collections.Counter = collections.Counter()
    for e in episodes:
        arrivals.update({tuple(k.split("|")): n for k, n in e["arrivals"].items()})
    for pattern in PATTERNS:
        returned, lost = arrivals[(pattern, "returned")], arrivals[(pattern, "lost")]
        print(f"  presses before arrival {pattern}: {returned} returned, {lost} lost "
              f"({lost / max(1, returned + lost):.1%})")
    late = [e for e in episodes if e["t432"] is not None]
    points = sum(e["score"] - 432 for e in late)
    contacts = sum(e["contacts_after_432"] for e in late)
    print(f"after 432 ({len(late)} episodes): {points:g} points, {contacts} contacts, "
          f"{points / max(1, contacts):.2f} points per contact")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("spec")
    parser.add_argument("--seeds", type=seeds_arg, default=seeds_arg("0-29"))
    parser.add_argument("--noop-max", type=int, default=0)
    parser.add_argument("--max-frames", type=int)
    parser.add_argument("--json", type=Path, help="also write every episode and loss here")
    args = parser.parse_args(argv)

    checked = load_checked_spec(args.spec)
    env = make_env(checked.spec.env)
    agent = Agent(checked)
    meanings = env.unwrapped.get_action_meanings()
    quiet = {meanings.index("NOOP"), meanings.index("FIRE")}
    right = meanings.index("RIGHT")
    frameskip = env.unwrapped._frameskip if isinstance(env.unwrapped._frameskip, int) else 1
    episodes, causes = [], collections.Counter()
    for seed in args.seeds:
        buffer: collections.deque = collections.deque(maxlen=80)
        state = {"score": 0.0, "lives": None, "t432": None, "t864": None, "vy": 0.0,
                 "contacts": 0, "life_contacts": 0, "life_start": 0.0, "late_contacts": 0}
        losses: list[dict] = []
        arrivals: collections.Counter = collections.Counter()

        def observe(step, frame, action, reward, info, ag, buffer=buffer, state=state,
                    losses=losses, arrivals=arrivals):
            aim = ag.hierarchy.units.get(AIM_UNIT)
            buffer.append((step, action, {**{k: ag.signals[k] for k in KEYS},
                                          "contact_offset": aim.output if aim else 0.0}))
            state["score"] += reward
            vy = ag.signals["ball_vy"]
            if state["vy"] > 0 > vy and ag.signals["ball_y"] > CONTACT_BELOW_Y:
                state["contacts"] += 1
                state["life_contacts"] += 1
                state["late_contacts"] += state["score"] >= 432
                before = [r[1] for r in list(buffer)[-4:-1]]  # up to the step of contact
                arrivals[press_pattern(before, quiet, right) + "|returned"] += 1
            state["vy"] = vy
            frames = info["episode_frame_number"]
            for wall in (432, 864):
                if state[f"t{wall}"] is None and state["score"] >= wall:
                    state[f"t{wall}"] = frames
            if state["lives"] is not None and info["lives"] < state["lives"]:
                seen = [r[2] for r in buffer if r[2]["ball_present"] == 1.0] or [buffer[-1][2]]
                rows = list(buffer)
                near = [i for i, r in enumerate(rows)
                        if r[2]["ball_present"] == 1.0 and r[2]["ball_y"] >= 170]
                k = near[-1] if near else len(rows) - 1
                before = [r[1] for r in rows[max(0, k - 2):k + 1]]  # up to the last sight
                arrivals[press_pattern(before, quiet, right) + "|lost"] += 1
                losses.append({"frame": frames, "score": state["score"],
                               "cause": classify(list(buffer), quiet),
                               "life": len(losses) + 1,
                               "paddle_width": seen[-1]["paddle_width"],
                               "ball_speed": round(abs(seen[-1]["ball_vy"]) / frameskip),
                               "cross_x": round(crossing(seen[-1]), 1),
                               "contacts": state["life_contacts"],
                               "points": state["score"] - state["life_start"]})
                state["life_contacts"], state["life_start"] = 0, state["score"]
            state["lives"] = info["lives"]

        result = run_episode(env, agent, seed, noop_max=args.noop_max,
                             max_frames=args.max_frames, observer=observe)
        causes.update(loss["cause"] for loss in losses)
        episodes.append({"seed": seed, "score": result.score, "frames": result.frames,
                         "lives_lost": result.lives_lost, "t432": state["t432"],
                         "t864": state["t864"], "contacts": state["contacts"],
                         "contacts_after_432": state["late_contacts"], "losses": losses,
                         "arrivals": dict(arrivals)})
        print(f"seed {seed}: score {result.score:g}  frames {result.frames}  lives lost "
              f"{result.lives_lost}  432 at frame {state['t432']}  864 at frame {state['t864']}"
              f"  contacts {state['contacts']} ({state['late_contacts']} after 432)", flush=True)
        for loss in losses:
            print(f"    frame {loss['frame']:6d}  score {loss['score']:4.0f}  life {loss['life']}  "
                  f"paddle {loss['paddle_width']:g}  ball vy {loss['ball_speed']:g}/frame  "
                  f"at x {loss['cross_x']:g}  "
                  f"{loss['contacts']} contacts {loss['points']:g} points  {loss['cause']}",
                  flush=True)
    env.close()
    scores = [e["score"] for e in episodes]
    print(f"{len(scores)} episode(s): mean {statistics.mean(scores):.2f}  median "
          f"{statistics.median(scores):g}  min {min(scores):g}  max {max(scores):g}  "
          f"864: {sum(s >= 864 for s in scores)}")
    print("lives lost by cause:", ", ".join(f"{c} {n}" for c, n in causes.most_common()))
    summarise(episodes)
    if args.json:
        args.json.write_text(json.dumps(episodes, indent=1) + "\n", encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())
