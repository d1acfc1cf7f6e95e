# Breakout: the four-level PCT tree of the paper, from raw pixels, no training.
#
#   distance  (paddle position; reference: the target)        -> wanted paddle velocity
#   direction (paddle velocity: direction and speed of motion)  -> velocity shortfall
#   position  (paddle position relative to the target)          -> wanted press rate
#   press     (the actuator's own signed press rate)            -> RIGHT / LEFT / NOOP
#
# Above the tree, the aim: where on the paddle to meet the ball. Breakout's paddle sets the
# ball's outgoing direction from where the ball meets it, so the contact offset (ball centre -
# paddle centre) is the player's one choice. The perception plugin predicts where the ball
# reaches the paddle's row (landing_x, through the brick wall and off the side walls) and, as
# the descending ball passes below the bricks (final_descent), which bricks each side's
# outgoing path would hit; it chooses nothing. The units choose:
#   loop, give_up  frames without a brick past 1500 (the ball in a loop near the end of a wall)
#                  and past 4000 (aiming has not helped);
#   alternate      the loop breaker's schedule: the right side for 600 frames, then the left, ...;
#   prefer, side   the side whose path hits more bricks, else the schedule's;
#   away           which side of the field's centre the ball lands on;
#   choice         the offset wanted now: 0 while bricks keep falling, +-3 px on the chosen side
#                  once in a loop, 30 px (the paddle between the ball and the centre: a life
#                  for no points, and the next ball, served slow, speeds up along another
#                  lattice of paths) once aiming has not helped either;
#   aim            that offset, taken once per descent (when final_descent rises) and held
#                  until the ball rises; distance's and position's references are
#                  landing_x - aim, the target.
# Once both walls are gone (864) no brick is left, so the remaining balls go the same way and
# the game ends; the emulator's Breakout stops responding at frame 65536 anyway.
#
# Why these numbers: one step of RIGHT moves the paddle's set-point 6 px (frameskip 1), and the
# drawn paddle follows its set-point with a lag, halving the gap each frame, so the set-point is
# paddle_x + paddle_vx, plus 6 px for a press made on the last step that does not show yet. With
# e = target - paddle_x, the tree's drive to the actuator is
#     position.gain * ((1 + distance.gain * direction.gain) * e - direction.gain * paddle_vx)
#     - press_rate.
# distance.gain 0.5 with direction.gain 2 makes the bracket 2 * (e - paddle_vx); position.gain
# 1/12 turns it into (e - paddle_vx) / 6 presses; press_rate_slow 1 makes press_rate the last
# step's press (+-1 or 0), and the dead band 0.5 is half a press. So the tree presses when the
# set-point, counting the presses already made, is more than half a press (3 px) from the
# target: it brakes on time and rests within +-3 px of it. position's limit 2 keeps pressing
# on every step while the paddle is far from the target.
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
    perception: {signals: {steps_since_brick: 1.0}}
    reference: 1499.5
    gain: -1.0
    output: sign
  give_up:
    description: frames since a brick fell against 4000; +1 once aiming has not helped either
    perception: {signals: {steps_since_brick: 1.0}}
    reference: 3999.5
    gain: -1.0
    output: sign
  alternate:
    description: the loop breaker's schedule, from 1500 frames without a brick; +1 right, -1 left
    perception: {signals: {steps_since_brick: 1.0}}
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
