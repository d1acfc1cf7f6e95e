# Breakout: the PCT agent of Gulrez & Mansell 2021 (arXiv:2108.01895), written in our units.
#
# Same four-level tree as hierarchies/breakout.yaml; what differs is the perception
# (plugin breakout_paper: crop below the bricks, Otsu, contours, straight-line landing point)
# and the parameters: the paper's gains k1 = -1, k2 = k3 = k4 = 1 and its button integrator.
#
# The paper's Fig. 2 equations, with MD = sign(bx - fx) (see docs/paper.md):
#   D = |bx - fx| + 5, e1 = R1 - D, R2 = k1 e1        (R1 = 0)
#   e2 = R2 - MD,  R3 = k2 e2
#   e3 = R3 -/+ fx, R4 = k3 e3                         (the sign follows MD)
#   e4 = R4 +/- bx, BP = k4 e4
# Multiplied by MD every level is one linear unit: the perceptions below are MD*D =
# target_dx + 5 MD, MD, -fx and bx, and the bottom output is BP*MD = 4 MD: +4 presses RIGHT,
# -4 LEFT, 0 nothing. bx is the target: the landing point while the ball descends, the middle
# (x = 70 of the paper's crop) while it ascends; MD is 0 inside that phase's dead band (6 px,
# half the paddle) and at the right wall, which is the paper's "the press stops" rule.
# The limits never bind (the paper's units do not saturate); they are there because the tree's
# upper units are limited ones.
name: breakout-paper
description: Gulrez & Mansell's PCT agent, reproduced with the framework's units.
env:
  id: BreakoutNoFrameskip-v4
  kwargs: {obs_type: rgb}
perception:
  plugin: breakout_paper
  params:
    crop: [94, 194, 9, 150]              # rows 94-193, columns 9-149
    contact_line: 188                    # the paddle's row (row 94 of the crop)
units:
  # the paper's control of where to be (game-specific, above the shared tree)
  target:
    description: the multi-mode reference; the landing_x point while the ball descends, the field's middle (79.0) otherwise
    switch: {function: selector, by: ball_descending, inputs: [79.0, {signal: landing_x}]}
  band:
    description: the dead band; 6 px while the ball descends, half the paddle's width otherwise
    switch: {function: selector, by: ball_descending, inputs: [{signal: paddle_width, scale: 0.5}, 6.0]}
  toward:
    description: the paper's move-direction comparator; sign(target - paddle), 0 inside the dead band
    perception: paddle_x
    reference: {unit: target}
    output: {function: sign, dead_band: {unit: band}, band_edge: outside}
  wall:
    description: +1 once the paddle is past the right wall (x 136 of the paper's crop = 145.0)
    switch: {compare: paddle_x, above: 145.0}
  left_only:
    description: the move direction without its + (RIGHT) value; -1 or 0
    perception: 0
    reference: {unit: toward}
    output: {function: limit, limit: [-1.0, 0.0]}
  move:
    description: the move direction after the wall rule (no RIGHT press past the wall)
    switch:
      function: selector
      by: {unit: wall, scale: 0.5, offset: 0.5}
      inputs: [{unit: toward}, {unit: left_only}]
  md:
    description: the paper's MD, taken only in frames where the ball moved (in the others the paper's loop does nothing)
    perception: 0
    output: {function: latch, trigger: ball_moved, sample: {unit: move}, track: true}
  # the paper's four levels, the shared tree
  distance:
    description: the paper's D = |bx - fx| + 5 (signed by MD), kept at R1 = 0
    perception: {signals: {paddle_x: -1.0}}
    reference: {units: {target: -1.0, md: -5.0}}
    gain: -1.0                           # k1
    output: {function: proportional, limit: [-10000.0, 10000.0]}
  direction:
    description: the paper's MD, sign of bx - fx (0 inside the dead band)
    perception: 0
    reference: {units: {distance: 1.0, md: -1.0}}
    gain: 1.0                            # k2
    output: {function: proportional, limit: [-10000.0, 10000.0]}
  position:
    description: the paddle's position fx (e3 = R3 + MD fx, signed form)
    perception: {signals: {paddle_x: -1.0}}
    reference: {unit: direction}
    gain: 1.0                            # k3
    output: {function: proportional, limit: [-10000.0, 10000.0]}
  press:
    description: the button press BP (e4 = R4 - MD bx, signed form); output 4 MD
    perception: 0
    reference: {units: {position: 1.0, target: -1.0}}
    gain: 1.0                            # k4
    output: {function: proportional}
actuator:
  input: press
  positive: RIGHT
  negative: LEFT
  neutral: NOOP
  dead_band: 1.0                         # the drive is 0 or +-4
  press_limit: 2                         # the paper's integrator: release every second frame
  launch: {action: FIRE, when: one_object, every: 1}   # FIRE held while only the paddle is seen
run:
  episodes: 1
  seed: 0
