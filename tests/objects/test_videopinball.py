"""Video Pinball's shipped spec on the real emulator: the plunger launch and the nudge."""

from __future__ import annotations

from support import HIERARCHIES

from pct_core.binding.check import load_checked_spec
from pct_core.binding.envs import make_env
from pct_core.play.agent import Agent

SPEC = HIERARCHIES / "videopinball.yaml"


def play(path, frames: int) -> tuple[list[str], list[dict[str, float]]]:
    """The action meanings pressed and the perception's signals, step by step (seed 100)."""
    checked = load_checked_spec(path)
    env = make_env(checked.spec.env)
    meanings = env.unwrapped.get_action_meanings()
    agent = Agent(checked)
    frame, _ = env.reset(seed=100)
    agent.reset(frame)
    pressed, signals = [], []
    for _ in range(frames):
        action = agent.act(frame)
        pressed.append(meanings[action])
        signals.append(dict(agent.signals))
        frame, *_ = env.step(action)
    env.close()
    return pressed, signals


def test_down_then_fire_between_launches_the_resting_ball():
    pressed, signals = play(SPEC, 60)
    rest = [s["rest_present"] for s in signals]
    assert pressed[:2] == ["DOWN", "FIRE"] and rest[0] == 1.0
    assert rest[-1] == 0.0  # the ball left the plunger


def test_without_between_the_plunger_is_never_released(write_yaml):
    text = SPEC.read_text(encoding="utf-8").replace(", between: FIRE", "")
    assert text != SPEC.read_text(encoding="utf-8")
    pressed, signals = play(write_yaml(text), 60)
    rest = [s["rest_present"] for s in signals]
    assert set(pressed) == {"DOWN", "NOOP"} and all(r == 1.0 for r in rest)


def test_fire_is_a_nudge_towards_the_ball_side_only_while_it_heads_into_the_gap():
    """FIRE in play (not launching) is always pressed with a flipper's direction (a nudge),
    only while the ball will cross the flippers' line within 3 px of their centre and 14
    frames, and towards the side it will cross on (LEFT while left of or at the centre)."""
    pressed, signals = play(SPEC, 11000)
    nudges = 0
    for meaning, s in zip(pressed, signals):
        if s["rest_present"] or "FIRE" not in meaning:
            continue
        nudges += 1
        assert abs(s["distance"]) < 3 and 0.5 < s["target_steps"] < 14
        assert meaning == ("LEFTFIRE" if s["distance"] > -0.25 else "RIGHTFIRE")
    assert nudges > 0
