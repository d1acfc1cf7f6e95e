# The round-5 breakout-v5.yaml (shipped until round 6), kept for benchmarks/last_steps.py.
# Breakout at frameskip 4 with sticky actions (ALE/Breakout-v5, the Machado et al. 2018 protocol):
# the same four-level tree, perception and aim units as breakout.yaml (see there); only the
# numbers that depend on the frameskip differ (the aim units count frames: steps_since_brick x 4).
#
#   distance  (paddle position; reference: the target)        -> wanted paddle velocity
#   direction (paddle velocity: direction and speed of motion)  -> velocity shortfall
#   position  (paddle position relative to the target)          -> wanted press rate
#   press     (the actuator's own signed press rate)            -> RIGHT / LEFT / NOOP
#
# Why these numbers: one step of RIGHT now holds the button 4 frames and moves the paddle's
# set-point 22-25 px; by the end of that step the drawn paddle has covered about half of it, one
# step later nearly all. So after a step without a press the set-point is where the paddle is
# (what is left is ~1/16 of the last step's motion: direction.gain is small), while after a
# press it is ~10 px ahead (press_rate, the last step's press, carries that). With
# e = target - paddle_x the drive to the actuator is
#     position.gain * ((1 + distance.gain * direction.gain) * e - direction.gain * paddle_vx)
#     - press_rate  =  0.1 * (e - 0.07 * paddle_vx) - press_rate,
# one unit of press_rate standing for 10 px. A dead band 0.7 (now 0.65-0.75, below) presses
# while that estimate of the set-point is more than 7 px from the target, finer than one press:
# the paddle hunts, and
# sticky actions (each frame repeats the previous action with probability 0.25) land every
# reversal a random multiple of 6 px off, until the paddle rests within 7 px of the target,
# where the 12-px paddle still meets the ball. A dead band of half a press (12 px) rests the
# paddle on a fixed 24-px grid and misses the landing points in between (mean ~200 instead of
# ~500 over 10 episodes, seeds 100-109).
#
# The band depends on the paddle's width (the actuator's dead_band_signals): 0.75 (7.5 px)
# for the 16-px paddle, whose catch window is about +-8 px, and 0.65 for the 12-px one (+-6
# px). The hunting also holds the paddle between
# two resting places by alternating RIGHT and LEFT, while the target is within 11 px minus the
# band of the midpoint; a ball met there is lost 10-17% of the time against about 1% at rest,
# so a narrower band (more alternation) loses (docs/results.md, "the dead band by paddle width").
#
# The perception differs in one parameter, bounces_keep_speed: at frameskip 4 the ball often
# bounces inside a step (off a brick, the top wall, the paddle), so it is seen to move less than
# its speed, or not at all, and the tracker used to report that as its velocity for a step (a
# landing point tens of px off, which the tree chased with a press it then had to undo); near
# a side wall the ball turns a pixel early or late and the velocity was re-estimated from one
# sample. Breakout keeps the ball's speed at every bounce, so the tracker keeps it too (mean
# 552 instead of 481 over the same 100 episodes; docs/results.md).
#
# The target leads the landing point: both references add 0.1 * ball_vx (0.8 px in the ball's
# direction of motion at the usual 8 px per step). Measured on the arrivals of seeds 0-29 with
# the paddle at rest (docs/results.md, "the target leads the landing point"), the ball is
# returned while (landing_x - paddle_x) * sign(ball_vx) is within about [-9, +4.5] px for the
# 12-px paddle and [-9.5, +7.5] for the 16-px one: the window's centre lies 1-2 px beyond
# landing_x in the ball's direction of motion (the ball meets the paddle a little further along
# its path), so a target on landing_x rests the paddle beyond the window's edge at one end of
# the band (at-rest losses 22 of 150 on seeds 0-29; with the lead 15; mean 648.8 instead of
# 605.8 over the same 100 episodes).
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
units:
  # the aim: where on the paddle to meet the ball (game-specific, above the shared tree)
  loop:
    description: frames since a brick fell against 1500; +1 once the ball is in a loop
    perception: {signals: {steps_since_brick: 4.0}}
    reference: 1499.5
    gain: -1.0
    output: sign
  give_up:
    description: frames since a brick fell against 4000; +1 once aiming has not helped either
    perception: {signals: {steps_since_brick: 4.0}}
    reference: 3999.5
    gain: -1.0
    output: sign
  alternate:
    description: the loop breaker's schedule, from 1500 frames without a brick; +1 right, -1 left
    perception: {signals: {steps_since_brick: 4.0}}
    reference: 1500.0
    gain: -1.0
    output: {function: cycle, period: 600.0, values: [1.0, -1.0]}
  prefer:
    description: the side whose outgoing path hits more bricks; +1 right, -1 left, 0 neither
    perception: {signals: {right_path_bricks: 1.0, left_path_bricks: -1.0}}
    reference: 0
    gain: -1.0
    output: sign
  side:
    description: the side to meet the ball on; the bricks' preference, else the schedule
    perception: {signals: {right_path_bricks: 1.0, left_path_bricks: -1.0}}
    reference: 0
    output: {function: selector, by: {unit: prefer, offset: 1}, inputs: [-1, {unit: alternate}, 1]}
  away:
    description: landing point right (+1) or left (-1) of the field's centre, 79.5
    perception: landing_x
    reference: 79.4999
    gain: -1.0
    output: sign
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
    reference: {unit: position}
    gain: 1.0
    output: {function: proportional}
actuator:
  input: press
  positive: RIGHT
  negative: LEFT
  neutral: NOOP
  dead_band: 0.35              # + 0.025 x paddle_width: 0.75 (16-px paddle), 0.65 (12-px)
  dead_band_signals: {paddle_width: 0.025}
  press_limit: 0
  press_rate_slow: 1
  launch: {action: FIRE, when: ball_absent, every: 2}
run:
  episodes: 1
  seed: 0
