# Pong under sticky actions and frameskip 4 (ALE/Pong-v5, the Machado et al. 2018 protocol):
# the same four-level tree as hierarchies/pong.yaml and breakout.yaml, other numbers.
#
#   distance  (paddle position; reference: the target)         -> wanted paddle velocity (0 here)
#   direction (paddle velocity)                                 -> how far the paddle still coasts
#   position  (paddle position, against the target less coast) -> wanted press drive
#   press     (the last step's press, in px of rest position)   -> LEFT (down) / RIGHT (up) / NOOP
#
# Why these numbers: one step is 4 frames, so one press step moves the paddle's rest position
# by about 21 px (15-27 px when a sticky action shortens or lengthens it), and after a release
# the paddle coasts on for about 3 steps. A tree that compares the paddle's *current* position
# with the target presses again before the last press has shown its effect and hunts around the
# target (10-15 px either side, up to the moment of contact): the tree before this one lost most
# of its points that way. This one controls where the paddle will *come to rest* if nothing
# more is pressed: paddle_y + 0.33 * paddle_vy (the coast) + 10.6 * the last step's press (what
# that press still adds), a least-squares fit under sticky actions (rms about 2.5 px; emulator
# RAM as the oracle, see docs/results.md, "Pong, machado protocol: where the points go"). So
# distance's gain is 0 (no velocity is wanted), direction's output is -0.33 * paddle_vy,
# position's reference is the target less that coast, and press perceives the actuator's last
# press (press_rate_slow: 1) at 10.6 px times position's gain, 0.18: the paddle rests within
# about +-5.6 px of the target (the actuator's dead band 1.0 over that gain); a narrower band
# hunts again (0.2: +14.3, 0.22: +10.0 on seeds 0-9), a wider one misses (0.12: +11.0).
# Above the tree, hold stops the presses in the last 6 steps before contact while the paddle,
# left alone, rests where it meets the ball (|crossing - rest| < 8 px): it offsets position's
# reference so that press's error is 0, so a move that would only improve the shot cannot be
# spoilt by a sticky action at the last moment.
# The shot units are pong.yaml's (see there; lock 1.5 steps = 6 frames). Only the steep edge
# shots (vy +-2, the paddle's end 4 px) win points against the built-in opponent, so the edge
# shots aim close to the ends (offsets 2 and 9.5; the +-5.6 px band then reaches the steep
# zone often and the paddle's end rarely) and are played when the opponent is predicted to
# miss them by 2 px or more (the shot unit's minimum). The opponent's model lets it meet the ball
# for 4 frames past its column (opponent_reach_frames: 4; the game returns balls up to x = 16):
# without that, the model predicted wins for steep shots down from rows 106-121 that the
# opponent always returned (35 of 35 on seeds 100-105), so the minimum had to be 4 px; with it,
# 2 px is enough and edge shots are played more often: games 10,000 frames shorter (median about
# 42,000 frames against 52,000; docs/results.md, "issue 15, round 5"). While the ball moves away
# the paddle waits at the field's centre.
# The game clock: the emulator freezes Pong at frame 65,210 (step 16,302), and a game that has
# not reached 21 by then ends there. urgency reads the core signal episode_step and, from step
# 8,000 (frame 32,000) on, raises both edge shots' scores by 1 px per 1,000 steps, up to 8 px at
# step 16,000: from step 12,000 an edge shot is played whenever the opponent is predicted to miss
# it at all, and later even when it is predicted to reach it by a few px, so the points come
# faster at the price of a few more conceded (100 episodes, round 2's tree: 1 game frozen; 5 with
# the ramp stopping at 4 px, 31 without the clock; with round 5's reach and 2 px minimum: none
# frozen, +19.27, the longest game 56,297 frames).
name: pong-v5
description: Pong under sticky actions (frameskip 4), the same tree as pong.yaml.
env:
  id: ALE/Pong-v5
  kwargs: {obs_type: grayscale}
perception:
  plugin: pong
  params:
    shots:                       # aimed contact offset (ball top - paddle top, px) -> speed out
      - {name: middle, offset: 6, vy: 0}         # the safe return
      - {name: top_edge, offset: 2, vy: -2}      # towards the top edge (steep up)
      - {name: bottom_edge, offset: 9.5, vy: 2}  # towards the bottom edge (steep down)
    away_target: centre
    opponent_reach_frames: 4     # the opponent still meets the ball up to 4 px past its column
units:
  # the shot: where on the paddle to meet the ball (game-specific, above the shared tree)
  lock:
    description: steps until the ball reaches our paddle against 1.5; +1 near contact
    perception: steps_to_crossing
    reference: 1.5
    output: sign
  urgency:
    description: px added to the edge shots' scores, 0 before step 8,000, 4 at step 12,000, 8 from 16,000 on
    perception: episode_step
    reference: 8000
    gain: -0.001
    output: {function: proportional, limit: [0.0, 8.0]}
  shot:
    description: the shot to play (0 safe); the one the opponent misses most, kept near contact
    perception: 0
    output:
      function: choose
      scores:
        - {signal: shot_margin_0}
        - {signals: {shot_margin_1: 1.0}, units: {urgency: 1.0}}
        - {signals: {shot_margin_2: 1.0}, units: {urgency: 1.0}}
      minimum: 2.0                # px an edge shot must beat the opponent by (4 before round 5)
      keep_above: 2.0             # a chosen edge shot is kept while it still does
      keep_while: {unit: lock}    # ... and near contact whatever the prediction says
      enable: ball_approaching    # the safe shot while the ball moves away
  variation:
    description: px added to the safe shot's offset, cycled over the returns of a rally
    perception: rally_hits
    reference: 0
    gain: -1.0
    output: {function: cycle, values: [0.0, 3.0, -3.0]}
  offset:
    description: ball top - paddle top wanted at contact for the chosen shot, px
    perception: 0
    output:
      function: selector
      by: {unit: shot}
      inputs: [{unit: variation, offset: 6.0}, 2.0, 9.5]
  contact:
    description: our paddle's top wanted at contact, px, within its reach (24-190)
    perception: 0
    reference: {signals: {crossing_y: 1.0}, units: {offset: -1.0}, value: -1.5}
    output: {function: proportional, limit: [24.0, 190.0]}
  # near contact, hold still while the paddle, left alone, meets the ball (above the tree)
  near:
    description: steps until the ball reaches our paddle against 6; +1 in the last 6 steps
    perception: steps_to_crossing
    reference: 6
    output: sign
  safe:
    description: +1 while the paddle, left alone, comes to rest where it meets the ball
    perception: {signals: {crossing_y: 1.0, paddle_y: -1.0, paddle_vy: -0.33, press_rate: -10.6}, transform: abs}
    reference: 8.0              # it meets the ball for |ball centre - paddle centre| <= 9 px
    output: sign
  hold:
    description: near contact with a paddle that will meet the ball, the offset that stops the presses
    perception: 0
    output:
      function: selector
      by: {units: {near: 0.5, safe: 0.5}}
      inputs:
        - 0.0
        - {signals: {paddle_y: 1.0, paddle_vy: 0.33, press_rate: 10.6}, units: {contact: -1.0}, value: -7.5}
  # the paper's four-level tree, shared with Breakout
  distance:
    description: paddle-to-target distance at our paddle's column; its reference the target
    perception: paddle_y
    reference: {units: {contact: 1.0}, value: 7.5}
    gain: 0.0
    output: {function: proportional, limit: [-24.0, 24.0]}
  direction:
    description: direction (and speed) of paddle motion, px per step
    perception: paddle_vy
    reference: {unit: distance}
    gain: 0.33
    output: {function: proportional, limit: [-96.0, 96.0]}
  position:
    description: where the paddle comes to rest if it is released now, relative to the target
    perception: paddle_y
    reference: {units: {direction: 1.0, contact: 1.0, hold: 1.0}, value: 7.5}
    gain: 0.18
    output: {function: proportional, limit: [-3.0, 3.0]}
  press:
    description: signed button-press drive, less what the last press still adds to the rest position
    perception: {signals: {press_rate: 1.908}}
    reference: {unit: position}
    gain: 1.0
    output: {function: proportional}
actuator:
  input: press
  positive: LEFT
  negative: RIGHT
  neutral: NOOP
  dead_band: 1.0
  press_limit: 0
  press_rate_slow: 1
  launch: {action: FIRE, when: serve_needed, every: 2}
run:
  episodes: 1
  seed: 0
