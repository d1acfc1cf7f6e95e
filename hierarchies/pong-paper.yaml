# Pong: the PCT agent of Gulrez & Mansell 2021 (arXiv:2108.01895), transposed to Pong's vertical
# axis, written in our units.
#
# The paper says the same model plays Pong; its Pong code is not public. This is
# breakout-paper.yaml with y for x: plugin pong_paper crops the field without the opponent
# (Otsu, contours), takes the straight line through the ball's last two positions to our
# paddle's column (no wall reflections), and targets that crossing while the ball approaches
# (dead band 6 px) and the middle of the field while it recedes (dead band half the paddle).
# Same gains (k1 = -1, k2 = k3 = k4 = 1), same signed form of the paper's equations (see
# breakout-paper.yaml and docs/paper.md): the bottom output is 4 MD. Pong moves the paddle up
# with RIGHT, so a positive drive (target below the paddle; + y is down) presses LEFT.
name: pong-paper
description: Gulrez & Mansell's PCT agent transposed to Pong, reproduced with the framework's units.
env:
  id: PongNoFrameskip-v4
  kwargs: {obs_type: rgb}
perception:
  plugin: pong_paper
  params:
    crop: [34, 194, 20, 144]             # the field's rows, right of the opponent's paddle
    contact_line: 139                    # one column before our paddle's face (x 140)
units:
  # the paper's control of where to be (game-specific, above the shared tree)
  target:
    description: the multi-mode reference; the crossing_y point while the ball approaches, the field's middle (114.0) otherwise
    switch: {function: selector, by: ball_approaching, inputs: [114.0, {signal: crossing_y}]}
  band:
    description: the dead band; 6 px while the ball approaches, half the paddle's height otherwise
    switch: {function: selector, by: ball_approaching, inputs: [{signal: paddle_height, scale: 0.5}, 6.0]}
  toward:
    description: the paper's move-direction comparator; sign(target - paddle), 0 inside the dead band
    perception: paddle_y
    reference: {unit: target}
    output: {function: sign, dead_band: {unit: band}, band_edge: outside}
  md:
    description: the paper's MD, taken only in frames where the ball moved (in the others the paper's loop does nothing)
    perception: 0
    output: {function: latch, trigger: ball_moved, sample: {unit: toward}, track: true}
  # the paper's four levels, the shared tree
  distance:
    description: the paper's D = |by - fy| + 5 (signed by MD), kept at R1 = 0
    perception: {signals: {paddle_y: -1.0}}
    reference: {units: {target: -1.0, md: -5.0}}
    gain: -1.0                           # k1
    output: {function: proportional, limit: [-10000.0, 10000.0]}
  direction:
    description: the paper's MD, sign of by - fy (0 inside the dead band)
    perception: 0
    reference: {units: {distance: 1.0, md: -1.0}}
    gain: 1.0                            # k2
    output: {function: proportional, limit: [-10000.0, 10000.0]}
  position:
    description: the paddle's position fy (e3 = R3 + MD fy, signed form)
    perception: {signals: {paddle_y: -1.0}}
    reference: {unit: direction}
    gain: 1.0                            # k3
    output: {function: proportional, limit: [-10000.0, 10000.0]}
  press:
    description: the button press BP (e4 = R4 - MD by, signed form); output 4 MD
    perception: 0
    reference: {units: {position: 1.0, target: -1.0}}
    gain: 1.0                            # k4
    output: {function: proportional}
actuator:
  input: press
  positive: LEFT
  negative: RIGHT
  neutral: NOOP
  dead_band: 1.0
  press_limit: 2
  launch: {action: FIRE, when: one_object, every: 1}
run:
  episodes: 1
  seed: 0
