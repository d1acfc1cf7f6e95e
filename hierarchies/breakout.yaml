# Breakout: the paper's four-level PCT tree (distance -> direction -> position -> press), from raw
# pixels, no training. Above the tree, the aim: where on the paddle to meet the ball, chosen by
# units from the perceiver's landing point and brick-path signals, with a loop breaker.
# Why these numbers: docs/results.md, "Breakout in detail".
name: breakout
description: Meet the ball where the paddle sends it towards the bricks.
env:
  id: BreakoutNoFrameskip-v4
  kwargs: {obs_type: grayscale}
perception:
  plugin: breakout
  params:
    aim_spread: 2.0            # a path hits a brick only if it does from every start +-2 px
units:
  # the aim: where on the paddle to meet the ball (game-specific, above the shared tree)
  loop:
    description: frames since a brick fell against 1500; +1 once the ball is in a loop
    switch: {compare: {signals: {steps_since_brick: 1.0}}, above: 1499.5}
  give_up:
    description: frames since a brick fell against 4000; +1 once aiming has not helped either
    switch: {compare: {signals: {steps_since_brick: 1.0}}, above: 3999.5}
  alternate:
    description: the loop breaker's schedule, from 1500 frames without a brick; +1 right, -1 left
    perception: {signals: {steps_since_brick: 1.0}}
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
  # the paper's four-level tree, shared with Pong
  distance:
    description: paddle-to-target distance at the paddle's row; its reference the target
    perception: paddle_x
    reference: {signals: {landing_x: 1.0}, units: {aim: -1.0}}
    gain: 0.5
    output: {function: proportional, limit: [-12.0, 12.0]}
  direction:
    description: direction (and speed) of paddle motion, px per step
    perception: paddle_vx
    reference: {unit: distance}
    gain: 2.0
    output: {function: proportional, limit: [-24.0, 24.0]}
  position:
    description: paddle position relative to the target, px
    perception: paddle_x
    reference: {units: {direction: 1.0, aim: -1.0}, signals: {landing_x: 1.0}}
    gain: 0.0833333
    output: {function: proportional, limit: [-2.0, 2.0]}
  press:
    description: signed button-press rate (-1 full LEFT .. +1 full RIGHT)
    perception: press_rate
    reference: {unit: position}
    gain: 1.0
    output: {function: proportional}
actuator:
  input: press
  positive: RIGHT
  negative: LEFT
  neutral: NOOP
  dead_band: 0.5
  press_limit: 0
  press_rate_slow: 1
  launch: {action: FIRE, when: ball_absent, every: 2}
run:
  episodes: 1
  seed: 0
