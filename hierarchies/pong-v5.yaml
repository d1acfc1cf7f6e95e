# Pong under sticky actions and frameskip 4 (ALE/Pong-v5, the Machado et al. 2018 protocol):
# the same four-level tree as hierarchies/pong.yaml and breakout.yaml, other numbers.
#
#   distance  (paddle position; reference: the target)       -> wanted paddle velocity
#   direction (paddle velocity: direction and speed of motion) -> velocity shortfall
#   position  (paddle position relative to the target)         -> wanted press rate
#   press     (the actuator's own signed press rate)           -> LEFT (down) / RIGHT (up) / NOOP
#
# Why other numbers: one step is 4 frames, so one press step moves the paddle's set-point by
# about 23 px (4 presses of ~5.7 px), or 17, 29 or 35 px when a sticky action shortens or
# lengthens it, and the paddle gets there over about two steps. The paddle cannot be placed
# more finely than that, so the tree is tuned to rest within about +-8 px of the target
# (position gain against the dead band) instead of hunting around it, braking for half the
# paddle's last step of motion (direction.gain / (1 + distance.gain * direction.gain) = 0.5).
# With +-8 px of placement the paddle's edges cannot be aimed at safely: the edge shots aim
# 3 px in from the middle and are only played when the opponent is predicted to miss them
# by 4 px or more (the shot unit's minimum; the shot units are pong.yaml's, see there, with
# a lock of 1.5 steps = 6 frames). While the ball moves away the paddle waits at the field's
# centre: a paddle that never has to move is never disturbed by sticky actions, and a rally of
# straight shots could then repeat for the rest of the episode.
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
      - {name: top_edge, offset: 3, vy: -2}      # towards the top edge (steep up)
      - {name: bottom_edge, offset: 9, vy: 2}    # towards the bottom edge (steep down)
    away_target: centre
units:
  # the shot: where on the paddle to meet the ball (game-specific, above the shared tree)
  lock:
    description: steps until the ball reaches our paddle against 1.5; +1 near contact
    perception: steps_to_crossing
    reference: 1.5
    output: sign
  shot:
    description: the shot to play (0 safe); the one the opponent misses most, kept near contact
    perception: 0
    output:
      function: choose
      scores: [{signal: shot_margin_0}, {signal: shot_margin_1}, {signal: shot_margin_2}]
      minimum: 4.0                # px an edge shot must beat the opponent by
      keep_above: 4.0             # a chosen edge shot is kept while it still does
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
      inputs: [{unit: variation, offset: 6.0}, 3.0, 9.0]
  contact:
    description: our paddle's top wanted at contact, px, within its reach (24-190)
    perception: 0
    reference: {signals: {crossing_y: 1.0}, units: {offset: -1.0}, value: -1.5}
    output: {function: proportional, limit: [24.0, 190.0]}
  # the paper's four-level tree, shared with Breakout
  distance:
    description: paddle-to-target distance at our paddle's column; its reference the target
    perception: paddle_y
    reference: {units: {contact: 1.0}, value: 7.5}
    gain: 0.1
    output: {function: proportional, limit: [-24.0, 24.0]}
  direction:
    description: direction (and speed) of paddle motion, px per step
    perception: paddle_vy
    reference: {unit: distance}
    gain: 0.526
    output: {function: proportional, limit: [-96.0, 96.0]}
  position:
    description: paddle position relative to the target, px
    perception: paddle_y
    reference: {units: {direction: 1.0, contact: 1.0}, value: 7.5}
    gain: 0.12
    output: {function: proportional, limit: [-3.0, 3.0]}
  press:
    description: signed button-press rate (-1 full RIGHT/up .. +1 full LEFT/down)
    perception: press_rate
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
  press_rate_slow: 3
  launch: {action: FIRE, when: serve_needed, every: 2}
run:
  episodes: 1
  seed: 0
