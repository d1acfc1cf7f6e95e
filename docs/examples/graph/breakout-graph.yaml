# breakout.yaml's four-level tree written with the control graph's new forms (see docs/graph.md),
# without breakout.yaml's aim units (its contact offset is 0 here: the ball is met centred):
#
# - `gap` is a perceptual unit: it perceives paddle_x - landing_x once, and `distance` and
#   `position` perceive gap's perception (`perception: {units: {gap: 1.0}}`). Perceptions are
#   computed bottom-up before any comparator, so they are this step's. gap's gain is 0: it
#   controls nothing, so its output (0) sets no reference.
# - gap and distance both read no unit's output, so both are on level 1 (a row in `pct draw`).
# - position's reference is a fan-in sum (`{units: {direction: 1.0}, value: 0.0}`), here of one
#   unit, which is the same number as `{unit: direction}`.
#
# Every number of the tree is the same as breakout.yaml's, so it plays the same game until
# breakout.yaml's aim would first meet the ball off-centre (1500 frames without a brick; a test
# checks the first 3000 frames of seed 3).
name: breakout-graph
description: breakout.yaml with a perceptual unit, two units on level 1 and a fan-in reference.
env:
  id: BreakoutNoFrameskip-v4
  kwargs: {obs_type: grayscale}
perception:
  plugin: breakout
  params:
    aim_spread: 2.0            # a path hits a brick only if it does from every start +-2 px
units:
  gap:
    description: the paddle's offset from the landing point, px; a perception the units below share
    perception: {signals: {paddle_x: 1.0, landing_x: -1.0}}
    gain: 0.0
  distance:
    description: paddle-to-target distance at the paddle's row; kept at 0
    perception: {units: {gap: 1.0}}
    reference: 0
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
    perception: {units: {gap: 1.0}}
    reference: {units: {direction: 1.0}, value: 0.0}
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
