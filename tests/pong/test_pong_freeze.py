"""The Pong freeze of ale-py 0.12, reached on the real emulator, scored as the screen shows it.

At episode frame 65,210 Pong breaks: the ball vanishes, the opponent's score
resets to 1 and the environment pays one spurious reward of (opponent's
points - 1). The episode loop must end the episode there, as ``frozen``, with
the score the screen showed just before. The RAM is the oracle for the points
on screen (RAM[13] the computer's, RAM[14] ours).

The player is scripted (it reads the RAM, which only tests may do): it returns
the ball while it is not ahead and lets the opponent score while it is, so
the game stays close and is still going at frame 65,210. Its first 65,000 frames are
restored from a saved state (tests/freeze_states.py); the rest plays through the episode loop.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from freeze_states import Saved, reach
from support import RamPlayer

from pct_core.binding.envs import make_env
from pct_core.games import game_facts
from pct_core.play.freeze import FreezeRule
from pct_core.play.runner import FROZEN, PlayState, end_reason, play
from pct_core.spec.model import EnvSpec

UP, DOWN, NOOP = 2, 3, 0  # PongNoFrameskip-v4's minimal action set: RIGHT moves up, LEFT down


class ClosePlayer(RamPlayer):
    """Returns the ball while the score is level or behind; concedes while ahead."""

    def choose(self, ram: np.ndarray) -> int:
        if ram[14] > ram[13]:  # ahead: wiggle and let the point go
            return DOWN if self.step % 2 else UP
        ball_y, paddle_centre = int(ram[54]) - 14, int(ram[51]) - 13 + 7
        if ball_y < paddle_centre - 2:
            return UP
        return DOWN if ball_y > paddle_centre + 2 else NOOP


def on_screen(ram: np.ndarray) -> tuple[int, int]:
    """(our points, the computer's points) as the RAM holds them."""
    return int(ram[14]), int(ram[13])


ENV = EnvSpec(id="PongNoFrameskip-v4", kwargs={"obs_type": "grayscale"})
SAVED = Saved("pong-65000", ENV.id, 65_000)
PLAYER = ClosePlayer


@pytest.fixture(scope="module")
def frozen_game():
    """The seed-0 game from frame 65,000 (saved) on to its freeze, through the episode loop."""
    env = make_env(ENV)
    player = PLAYER(env)
    ale = env.unwrapped.ale
    result = reach(env, player, SAVED)
    points = on_screen(ale.getRAM())
    assert result.score == points[0] - points[1]  # what the loop counted is what the screen shows
    seen: dict = {"points": points,
                  "state": (ale.cloneState(), result.lives, result.frame)}

    def watch(step, frame, action, reward, info, agent) -> None:
        seen["points"] = on_screen(ale.getRAM())

    play(env, player, result, observer=watch)  # the freeze rule of the env's game
    yield env, player, result, seen
    env.close()


def test_pong_game_ends_frozen_at_the_freeze_frame(frozen_game):
    _, _, result, seen = frozen_game
    assert result.frozen and end_reason(result.terminated, result.truncated, result.frozen) == FROZEN
    assert not result.terminated and not result.truncated
    assert result.frame_number == game_facts("Pong").freeze_frame == 65_210
    ours, theirs = seen["points"]
    assert ours + theirs >= 3, "the game must be under way at the freeze"


def test_recorded_score_is_the_score_on_screen_before_the_freeze(frozen_game):
    _, _, result, seen = frozen_game
    ours, theirs = seen["points"]
    assert result.score == ours - theirs
    # The freezing step paid (opponent's points - 1); it is kept apart, not counted.
    assert result.freeze_reward == theirs - 1


def _replay_from_clone(frozen_game, rule: FreezeRule):
    env, player, _, seen = frozen_game
    state_65k, lives, frame = seen["state"]
    env.unwrapped.ale.restoreState(state_65k)
    state = PlayState(frame, lives, 65_000)
    play(env, player, state, frame_cap=65_400, freeze=rule)
    return state


def test_the_spurious_reward_alone_marks_the_freeze(frozen_game):
    """The game-agnostic test: a reward larger than one step can pay (Pong: 1)."""
    _, _, result, _ = frozen_game
    if result.freeze_reward <= 1:
        pytest.skip("this game froze with the opponent at 2 points or fewer")
    state = _replay_from_clone(frozen_game, FreezeRule(max_step_reward=1))
    assert state.frozen and state.frame_number == 65_210
    assert state.freeze_reward == result.freeze_reward and state.score == 0


def test_without_a_rule_the_freeze_pays_a_reward_the_screen_never_showed(frozen_game):
    env, _, result, _ = frozen_game
    state = _replay_from_clone(frozen_game, FreezeRule(math.inf, math.inf))
    assert not state.frozen and state.frame_number >= 65_400
    assert state.score == result.freeze_reward  # the spurious reward, counted
    ours, theirs = on_screen(env.unwrapped.ale.getRAM())
    assert theirs == 1
