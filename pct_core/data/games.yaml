# Per-game facts used by `pct eval`, `pct report` and the episode loop, keyed by the game's name
# as it appears in its environment ids (ALE/<Game>-v5, <Game>NoFrameskip-v4).
#
# max_score: the highest score the game allows; an episode reaching it is a "perfect game".
#   Breakout: 6 rows x 18 bricks worth 1, 4 or 7 points (two rows each) = 432 per wall, and the
#   game refills the wall once: 864 (checked in the emulator).
#   Pong: a game is won at 21 points.
# min_score: the lowest possible score (Pong: losing 0-21).
# max_step_reward: the largest |reward| one environment step (frameskip 1-4) can give in real
#   play. A step giving more is an emulator freeze: the episode ends there, that reward is not
#   counted (see docs/protocols.md, "Emulator freezes").
#   Pong: one point at a time (a point is followed by a new serve, far more than 4 frames).
#   Breakout: one brick is at most 7 points; 14 (two top-row bricks in one step) is a safe bound.
# freeze_frame: the episode frame at which the game stops being playable under ale-py 0.12
#   (measured; see docs/protocols.md). The step that reaches it ends the episode as frozen and
#   its reward is not counted.
#   Pong: at frame 65,210 the ball vanishes, the opponent's score resets to 1 and the
#   environment emits one spurious reward of (opponent's points - 1).
#   Breakout: at frame 65,536 the ball vanishes and FIRE no longer serves a new one.
games:
  Breakout:
    max_score: 864
    min_score: 0
    max_step_reward: 14
    freeze_frame: 65536
  Pong:
    max_score: 21
    min_score: -21
    max_step_reward: 1
    freeze_frame: 65210
