"""Emulator freezes: when a game stops being playable while the episode goes on.

Under ale-py 0.12 some games break at a fixed episode frame (measured: Pong at
65,210, where the ball vanishes, the opponent's score resets to 1 and one
spurious reward of (opponent's points - 1) is paid; Breakout at 65,536, where
the ball vanishes and FIRE no longer serves). An episode that reaches such a
point would otherwise run on to the 108,000-frame cap and, in Pong, count a
reward the game never showed on screen.

Two tests, both taken from ``pct_core/data/games.yaml``:

* a step whose |reward| is larger than the game can pay in one step
  (``max_step_reward``): game-agnostic, it catches any freeze that pays a
  spurious reward;
* the step that reaches the game's known ``freeze_frame``: this also catches
  the freezes that pay nothing, or a spurious reward within the normal range
  (Pong with the opponent at 0-2 points).

The step that shows either ends the episode as frozen, and its reward is not
counted: the score is the one on screen just before the freeze.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import gymnasium as gym

from pct_core.games import game_facts, game_name


@dataclass(frozen=True)
class FreezeRule:
    """What marks a freeze in one game; the defaults never fire."""

    max_step_reward: float = math.inf
    """A step whose |reward| is larger than this is a freeze."""
    freeze_frame: float = math.inf
    """The first step whose episode frame number reaches this is a freeze."""

    @classmethod
    def for_env_id(cls, env_id: str) -> FreezeRule:
        """The rule for the game ``env_id`` plays (one that never fires for an unknown game)."""
        game = game_name(env_id)
        if game is None:
            return cls()
        facts = game_facts(game)
        return cls(max_step_reward=(math.inf if facts.max_step_reward is None
                                    else float(facts.max_step_reward)),
                   freeze_frame=(math.inf if facts.freeze_frame is None
                                 else int(facts.freeze_frame)))

    @classmethod
    def for_env(cls, env: gym.Env) -> FreezeRule:
        spec = env.spec
        return cls() if spec is None else cls.for_env_id(spec.id)
