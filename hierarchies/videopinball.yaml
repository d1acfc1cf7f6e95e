# Video Pinball from YAML only: the generic `objects` perception (no game plugin).
# The ball is purple like the walls, so it is seen only where no wall is: the field above the
# flippers (rows 146-181) and its rest on the plunger (DOWN one step, then FIRE, launches it).
# The tree flips the flipper on the ball's side of where it will reach the flippers' line;
# `wait` widens the dead band while the ball is far (or unseen), so a flipper rises only late.
name: videopinball
description: Flips the flipper on the side where the ball comes down; launches a resting ball.
env:
  id: ALE/VideoPinball-v5
  frameskips: [1, 4]
  kwargs: {repeat_action_probability: 0.0, frameskip: 1}
perception:
  plugin: objects
  params:
    player: flippers
    axis: x
    target: ball
    line: 183
    velocity_unit: frame
    objects:
      flippers: {colours: [[236, 236, 236]], rows: [174, 192], columns: [60, 100]}
      ball: {colours: [[104, 72, 198]], rows: [146, 182], columns: [34, 126]}
      rest: {colours: [[104, 72, 198]], rows: [126, 136], columns: [148, 151]}
units:
  wait:
    description: dead band widening, px per frame until the ball arrives (100 while unseen)
    perception: {signals: {target_steps: 1.0, ball_absent: 100.0}}
    reference: 0
    gain: -1.0
  distance:
    description: flippers' centre minus where the ball will reach their line (px)
    perception: distance
    reference: 0
    gain: 0.5
    output: {function: proportional, limit: [-12.0, 12.0]}
  direction:
    description: the flippers' box velocity along x (px per frame)
    perception: player_v
    reference: {unit: distance}
    gain: 2.0
    output: {function: proportional, limit: [-24.0, 24.0]}
  position:
    description: flippers minus ball (px)
    perception: distance
    reference: {unit: direction}
    gain: 0.25
    output: {function: proportional, limit: [-2.0, 2.0]}
  press:
    description: signed flipper press (-1 left flipper .. +1 right flipper)
    perception: press_rate
    reference: {unit: position}
    gain: 1.0
    output: {function: proportional}
actuator:
  input: press
  positive: RIGHT
  negative: LEFT
  neutral: FIRE
  dead_band: 0.5
  dead_band_units: {wait: 0.3}
  press_rate_slow: 1
  launch: {action: DOWN, when: rest_present, every: 2}
run:
  episodes: 1
  seed: 100
