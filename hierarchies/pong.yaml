# Pong: the same four-level PCT tree as Breakout, from raw pixels, no training. Above the tree,
# the shot: the units choose the shot the opponent misses by most (from the perceiver's
# shot_margin_i) and where on the paddle to meet the ball.
# Why these numbers: docs/results.md, "Pong in detail".
name: pong
description: Meet the ball at the paddle offset that sends it past the opponent.
env:
  id: PongNoFrameskip-v4
  kwargs: {obs_type: grayscale}
perception:
  plugin: pong
  params:
    shots:                       # aimed contact offset (ball top - paddle top, px) -> speed out
      - {name: middle, offset: 6, vy: 0}         # the safe return
      - {name: top_edge, offset: 0, vy: -2}      # steep up (the paddle's top 3 px)
      - {name: bottom_edge, offset: 12, vy: 2}   # steep down (its bottom 4 px)
units:
  # the shot: where on the paddle to meet the ball (game-specific, above the shared tree)
  lock:
    description: steps until the ball reaches our paddle against 6.0; +1 near contact
    switch: {compare: steps_to_crossing, below: 6.0}
  shot:
    description: the shot to play (0 safe); the one the opponent misses most, kept near contact
    switch:
      function: choose
      scores: [{signal: shot_margin_0}, {signal: shot_margin_1}, {signal: shot_margin_2}]
      minimum: 1.0                # px an edge shot must beat the opponent by
      keep_above: 1.0             # a chosen edge shot is kept while it still does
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
    switch:
      function: selector
      by: {unit: shot}
      inputs: [{unit: variation, offset: 6.0}, 0.0, 12.0]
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
    output: {function: proportional, limit: [-6.0, 6.0]}
  direction:
    description: direction (and speed) of paddle motion, px per step
    perception: paddle_vy
    reference: {unit: distance}
    gain: 4.0
    output: {function: proportional, limit: [-24.0, 24.0]}
  position:
    description: paddle position relative to the target, px
    perception: paddle_y
    reference: {units: {direction: 1.0, contact: 1.0}, value: 7.5}
    gain: 0.1
    output: {function: proportional, limit: [-2.0, 2.0]}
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
  dead_band: 0.45
  press_limit: 0
  press_rate_slow: 3
  launch: {action: FIRE, when: serve_needed, every: 2}
run:
  episodes: 1
  seed: 0
