"""Video Pinball's shipped spec on the real emulator: the plunger launch and the nudge."""

from __future__ import annotations

from support import HIERARCHIES

from pct_core.binding.check import load_checked_spec
from pct_core.binding.envs import make_env
from pct_core.play.agent import Agent

SPEC = HIERARCHIES / "videopinball.yaml"


def play(path, frames: int) -> tuple[list[str], list[float]]:
    """The action meanings pressed and the ``rest_present`` signal, frame by frame (seed 100)."""
    checked = load_checked_spec(path)
    env = make_env(checked.spec.env)
    meanings = env.unwrapped.get_action_meanings()
    agent = Agent(checked)
    frame, _ = env.reset(seed=100)
    agent.reset(frame)
    pressed, rest = [], []
    for _ in range(frames):
        action = agent.act(frame)
        pressed.append(meanings[action])
        rest.append(agent.signals["rest_present"])
        frame, *_ = env.step(action)
    env.close()
    return pressed, rest


def test_down_then_fire_between_launches_the_resting_ball():
    pressed, rest = play(SPEC, 60)
    assert pressed[:2] == ["DOWN", "FIRE"] and rest[0] == 1.0
    assert rest[-1] == 0.0  # the ball left the plunger


def test_without_between_the_plunger_is_never_released(write_yaml):
    text = SPEC.read_text(encoding="utf-8").replace(", between: FIRE", "")
    assert text != SPEC.read_text(encoding="utf-8")
    pressed, rest = play(write_yaml(text), 60)
    assert set(pressed) == {"DOWN", "NOOP"} and all(r == 1.0 for r in rest)


def test_a_ball_heading_into_the_gap_is_nudged_one_way():
    """Seen on seed 100: while the ball will cross between the flippers, FIRE is held with one
    flipper's direction (a nudge); a nudge never switches side while the ball comes down."""
    pressed, _ = play(SPEC, 11000)
    nudges = [i for i, meaning in enumerate(pressed) if meaning in ("LEFTFIRE", "RIGHTFIRE")]
    assert nudges
    runs = [[nudges[0]]]
    for i in nudges[1:]:
        if i == runs[-1][-1] + 1:
            runs[-1].append(i)
        else:
            runs.append([i])
    assert all(len({pressed[i] for i in run}) == 1 for run in runs)
