# Pong under the machado protocol (frameskip 4, sticky actions 0.25): the four-level tree and shot
# units of pong.yaml; the tree controls where the paddle will come to rest (one press moves it
# about 21 px, and it coasts 3 steps), and the game clock makes edge shots likelier late on.
# The game meets a ball rising into the paddle only 2 px above its top but several px below
# its bottom, and a falling ball the other way round (crossing_vy, the ball's vertical velocity
# at our column, says which): the edge shot on the narrow side is not played, and the paddle
# is held still wherever it will meet the ball. Only the paddle's outermost px send the ball
# off steeply (2 px a frame, the only shots the opponent misses): the edge shots aim there.
# In the last three steps the press most likely to meet the ball is made (look-ahead catch).
# Why these numbers: docs/results.md, "Pong in detail".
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
      - {name: top_edge, offset: -3, vy: -2}     # towards the top edge (steep up)
      - {name: bottom_edge, offset: 13, vy: 2}   # towards the bottom edge (steep down)
    away_target: centre
    opponent_reach_frames: 4     # the opponent still meets the ball up to 4 px past its column
lookahead:
  # the chance that the paddle meets the ball within three steps, for each press now (each then
  # followed by the best presses): the paddle's response to sticky presses (pct_pong.contact)
  catch:
    model: paddle_window
    candidates: {rest: 0, up: 1, down: -1}
    horizon: 3
    params: {kernel: numba}
units:
  # the shot: where on the paddle to meet the ball (game-specific, above the shared tree)
  lock:
    description: steps until the ball reaches our paddle against 1.5; +1 near contact
    switch: {compare: steps_to_crossing, below: 1.5}
  urgency:
    description: px added to the edge shots' scores, 0 before step 4,000, 4 at step 8,000, 8 from 12,000 on
    perception: episode_step
    reference: 4000
    gain: -0.001
    output: {function: proportional, limit: [0.0, 8.0]}
  rising:
    description: px taken from the top-edge shot's score, 2 per px/step of a ball rising into our paddle (up to 16; never played then)
    perception: crossing_vy
    reference: 0
    gain: -2.0
    output: {function: proportional, limit: [-16.0, 0.0]}
  falling:
    description: px taken from the bottom-edge shot's score, 2 per px/step of a ball falling into our paddle (up to 16; never played then)
    perception: crossing_vy
    reference: 0
    gain: 2.0
    output: {function: proportional, limit: [-16.0, 0.0]}
  shot:
    description: the shot to play (0 safe); the one the opponent misses most, kept near contact
    switch:
      function: choose
      scores:
        - {signal: shot_margin_0}
        - {signals: {shot_margin_1: 1.0}, units: {urgency: 1.0, rising: 1.0}}
        - {signals: {shot_margin_2: 1.0}, units: {urgency: 1.0, falling: 1.0}}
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
    switch:
      function: selector
      by: {unit: shot}
      inputs: [{unit: variation, offset: 6.0}, -3.0, 13.0]
  contact:
    description: our paddle's top wanted at contact, px, within its reach (24-190)
    perception: 0
    reference: {signals: {crossing_y: 1.0}, units: {offset: -1.0}, value: -1.5}
    output: {function: proportional, limit: [24.0, 190.0]}
  # near contact, hold still while the paddle, left alone, meets the ball (above the tree)
  near:
    description: steps until the ball reaches our paddle against 6; +1 in the last 6 steps
    switch: {compare: steps_to_crossing, below: 6}
  speed:
    description: the ball's vertical speed at our column, px per step (|crossing_vy|; perceived by the switches below)
    perception: {signals: {crossing_vy: 1.0}, transform: abs}
    reference: 0
    gain: 0.0
  safe_top:
    description: +1 while the paddle, left alone, comes to rest with its top at most 2 px below the ball's (for a ball falling at 2 px a frame at least 1 px above it)
    switch:  # ball top - paddle top = crossing_y - rest + 6 > -2 + 0.1875 * (crossing_vy + speed)
      compare: {signals: {crossing_y: 1.0, paddle_y: -1.0, paddle_vy: -0.33, press_rate: -10.6, crossing_vy: -0.1875}, units: {speed: -0.1875}}
      above: -8.0
  safe_bottom:
    description: +1 while the paddle, left alone, comes to rest with its top less than 14 px above the ball's (15.5 px for a ball rising at 2 px a frame, 12.5 falling)
    switch:  # ball top - paddle top < 14 - 0.1875 * crossing_vy (a compare's units are their perceptions: rising's is crossing_vy)
      compare: {signals: {crossing_y: 1.0, paddle_y: -1.0, paddle_vy: -0.33, press_rate: -10.6}, units: {rising: 0.1875}}
      below: 8.0
  hold:
    description: near contact with a paddle that will meet the ball, the offset that stops the presses
    switch:
      function: selector
      by: {units: {near: 0.5, safe_top: 0.5, safe_bottom: 0.5}, value: -0.6}  # 1 only if all three are +1
      inputs:
        - 0.0
        - {signals: {paddle_y: 1.0, paddle_vy: 0.33, press_rate: 10.6}, units: {contact: -1.0}, value: -7.5}
  # the last three steps before contact: the press most likely to meet the ball
  catch_press:
    description: 0 leaves the tree's press; 1 rest, 2 RIGHT (up), 3 LEFT (down), whichever is likeliest to meet the ball in the last three steps (rest unless a press is 2% likelier)
    switch:
      function: choose
      scores: [-1, {signals: {catch.rest: 1.0}, value: 0.02}, {signal: catch.up}, {signal: catch.down}]
      enable: catch.active
  push:
    description: the press catch_press wants, as a press drive far beyond the tree's own (+-3); -20 RIGHT (up), +20 LEFT (down), else 0
    switch: {function: selector, by: {unit: catch_press}, inputs: [0, 0, -20, 20]}
  rest:
    description: 1 while catch_press wants the paddle at rest; it widens the actuator's dead band past any drive
    switch: {function: selector, by: {unit: catch_press}, inputs: [0, 1, 0, 0]}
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
    reference: {units: {position: 1.0, push: 1.0}}
    gain: 1.0
    output: {function: proportional}
actuator:
  input: press
  positive: LEFT
  negative: RIGHT
  neutral: NOOP
  dead_band: 1.0
  dead_band_units: {rest: 100.0}  # catch_press's rest: no drive presses
  press_limit: 0
  press_rate_slow: 1
  launch: {action: FIRE, when: serve_needed, every: 2}
run:
  episodes: 1
  seed: 0
