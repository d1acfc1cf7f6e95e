# Breakout under the machado protocol (frameskip 4, sticky actions 0.25): the four-level tree and
# aim units of breakout.yaml with numbers for frameskip 4 (one press moves the paddle 22-25 px),
# the dead band by paddle width, a target that leads the landing point, and the `contact` unit
# that chooses the likeliest catch in the last four steps (the look-ahead `catch`).
# Why these numbers: docs/results.md, "Breakout in detail".
name: breakout-v5
description: Meet the ball where the paddle sends it towards the bricks.
env:
  id: ALE/Breakout-v5           # frameskip 4, sticky actions 0.25
  kwargs: {obs_type: grayscale, full_action_space: true}
perception:
  plugin: breakout
  params:
    aim_spread: 2.0            # a path hits a brick only if it does from every start +-2 px
    bounces_keep_speed: true   # a bounce inside a step keeps the ball's speed (see above)
lookahead:
  # the chance that the paddle meets the ball within four steps, for each press now (each then
  # followed by the best presses): the paddle's response to sticky presses (pct_breakout.contact)
  catch:
    model: paddle_response
    candidates: {rest: 0, right: 1, left: -1}
    horizon: 4
    params: {kernel: numba}    # the same chances as kernel: python, about 6 times faster
units:
  # the aim: where on the paddle to meet the ball (game-specific, above the shared tree)
  loop:
    description: frames since a brick fell against 1500; +1 once the ball is in a loop
    switch: {compare: {signals: {steps_since_brick: 4.0}}, above: 1499.5}
  give_up:
    description: frames since a brick fell against 4000; +1 once aiming has not helped either
    switch: {compare: {signals: {steps_since_brick: 4.0}}, above: 3999.5}
  alternate:
    description: the loop breaker's schedule, from 1500 frames without a brick; +1 right, -1 left
    perception: {signals: {steps_since_brick: 4.0}}
    reference: 1500.0
    gain: -1.0
    output: {function: cycle, period: 600.0, values: [1.0, -1.0]}
  prefer:
    description: the side whose outgoing path hits more bricks; +1 right, -1 left, 0 neither
    switch: {compare: {signals: {right_path_bricks: 1.0, left_path_bricks: -1.0}}, above: 0}
  side:
    description: the side to meet the ball on; the bricks' preference, else the schedule
    perception: {signals: {right_path_bricks: 1.0, left_path_bricks: -1.0}}
    reference: 0
    output: {function: selector, by: {unit: prefer, offset: 1}, inputs: [-1, {unit: alternate}, 1]}
  away:
    description: landing point right (+1) or left (-1) of the field's centre, 79.5
    switch: {compare: landing_x, above: 79.4999}
  choice:
    description: the contact offset wanted now, px; 0, +-3 on the chosen side, or 30 to let go
    perception: steps_since_brick
    reference: 0
    output:
      function: selector
      by: {units: {loop: 0.5, give_up: 0.5}, value: 1}
      inputs: [0.0, {unit: side, scale: 3.0}, {unit: away, scale: 30.0}]
  aim:
    description: ball centre - paddle centre wanted at contact, chosen once per descent, px
    perception: ball_dx
    reference: {unit: choice}
    output: {function: latch, trigger: final_descent, sample: {unit: choice}, release: true}
  # the last four steps before contact: the press most likely to meet the ball
  contact:
    description: 0 leaves the tree's press; 1 rest, 2 RIGHT, 3 LEFT, whichever is likeliest to meet the ball in the last four steps (not while the loop breaker aims or lets go)
    switch:
      function: choose
      scores: [-1, {signal: catch.rest}, {signal: catch.right}, {signal: catch.left}]
      enable: {signals: {catch.active: 1.0}, units: {loop: -0.5}, value: -0.5}
  push:
    description: the press contact wants, as a press-rate reference far beyond the tree's own (+-3); +20 RIGHT, -20 LEFT, else 0
    switch: {function: selector, by: {unit: contact}, inputs: [0, 0, 20, -20]}
  hold:
    description: 1 while contact wants the paddle at rest; it widens the actuator's dead band past any drive
    switch: {function: selector, by: {unit: contact}, inputs: [0, 1, 0, 0]}
  # the paper's four-level tree, shared with Pong
  distance:
    description: paddle-to-target distance at the paddle's row; its reference the target
    perception: paddle_x
    reference: {signals: {landing_x: 1.0, ball_vx: 0.1}, units: {aim: -1.0}}
    gain: 0.5
    output: {function: proportional, limit: [-12.0, 12.0]}
  direction:
    description: direction (and speed) of paddle motion, px per step
    perception: paddle_vx
    reference: {unit: distance}
    gain: 0.0725
    output: {function: proportional, limit: [-24.0, 24.0]}
  position:
    description: paddle position relative to the target, px
    perception: paddle_x
    reference: {units: {direction: 1.0, aim: -1.0}, signals: {landing_x: 1.0, ball_vx: 0.1}}
    gain: 0.0965
    output: {function: proportional, limit: [-3.0, 3.0]}
  press:
    description: signed button-press rate (-1 full LEFT .. +1 full RIGHT)
    perception: press_rate
    reference: {units: {position: 1.0, push: 1.0}}
    gain: 1.0
    output: {function: proportional}
actuator:
  input: press
  positive: RIGHT
  negative: LEFT
  neutral: NOOP
  dead_band: 0.35              # + 0.025 x paddle_width: 0.75 (16-px paddle), 0.65 (12-px)
  dead_band_signals: {paddle_width: 0.025}
  dead_band_units: {hold: 100.0}  # contact's rest: no drive presses
  press_limit: 0
  press_rate_slow: 1
  launch: {action: FIRE, when: ball_absent, every: 2}
run:
  episodes: 1
  seed: 0
