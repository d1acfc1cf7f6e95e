"""The shipped Tennis hierarchy on the real emulator: it sees our (pink) player, serves, returns
the ball at the racket's edge that angles it back cross-court, and wins the first points
(a short game under the machado protocol, the RAM as the oracle)."""

from __future__ import annotations

from support import HIERARCHIES

import pct_core

SPEC = HIERARCHIES / "tennis.yaml"
# RAM (oracle only; OCAtari's tennis annotations): 80 the field orientation (0: we play the
# upper court), 26 the upper player's x, 16 the ball's x (screen x + 2), 55 the shadow's height
# on the court (it grows towards the upper baseline).
ORIENTATION, UPPER_X, BALL_X, SHADOW_Y = 80, 26, 16, 55


def test_the_player_angles_its_returns_cross_court_and_wins_points():
    agent = pct_core.load(SPEC, protocol="machado")  # frameskip 4, sticky actions
    env = agent.make_env()
    try:
        ale = env.unwrapped.ale
        frame, _ = env.reset(seed=102)
        agent.reset(frame, seed=102)
        won, lost, near, steps = 0, 0, 0, 420
        shadow, ball = [], []
        for _ in range(steps):
            frame, reward, terminated, truncated, _ = env.step(agent.act(frame))
            won += reward > 0
            lost += reward < 0
            ram = ale.getRAM().astype(int)
            assert ram[ORIENTATION] == 0  # the first game: we serve from the upper court
            # our box centre is within the sprite (13 px from the RAM x; the racket sticks out
            # left or right, and the running poses move the box by 4 px)
            near += -1 <= agent.signals["player_x"] - ram[UPPER_X] <= 12
            shadow.append(ram[SHADOW_Y])
            ball.append(ram[BALL_X] - 2)
            assert not (terminated or truncated)
    finally:
        env.close()
    assert near >= 0.9 * steps, near
    # our hits: the shadow comes to the upper court and turns back towards the opponent
    hits = [i for i in range(1, steps - 6) if shadow[i - 1] < shadow[i] > shadow[i + 1]]
    right = [i for i in hits if ball[i] > 80]
    assert len(hits) >= 5 and len(right) >= 2, hits  # served and returned, rally after rally
    for i in right:  # met right of the middle, the ball goes back to the left
        assert ball[i + 5] - ball[i] <= -5, (i, ball[i], ball[i + 5])
    # a ball met in the middle with the racket's centre comes back (the mutant with a
    # constant aim wins one point here and loses the next)
    assert won >= 2 and lost == 0, (won, lost)
