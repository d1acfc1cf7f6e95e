# Video Pinball from YAML only: the generic `objects` perception (no game plugin).
# The ball is purple like the walls, so it is seen only where no wall is: the field above the
# flippers (rows 146-181) and its rest on the plunger (DOWN one step, then FIRE, launches it).
# The tree flips the flipper on the ball's side; `wait` lets a flipper rise only late. A ball
# heading into the gap between the flippers is nudged (FIRE with LEFT or RIGHT) onto one.
name: videopinball
description: Flips the flipper on the side where the ball comes down; nudges it out of the gap.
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
    velocity_steps: 6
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
  ingap:
    description: +1 while the ball will cross the flippers' line in the gap between them
    switch: {compare: {signals: {distance: 1.0}, transform: abs}, below: 3}
  coming:
    description: +1 while the ball comes down towards the flippers' line
    switch: {compare: target_steps, above: 0.5}
  soon:
    description: +1 while the ball is at most 14 frames from the flippers' line
    switch: {compare: target_steps, below: 14}
  nudge:
    description: 1 while all three hold (nudge now), else 0
    perception: 0
    reference: {units: {ingap: 1.0, coming: 1.0, soon: 1.0}, value: -2.0}
    gain: 1.0
    output: {function: proportional, limit: [0.0, 1.0]}
  side:
    description: +1 while the ball will cross left of (or at) the flippers' centre, else -1
    switch: {compare: distance, above: -0.25}
  lean:
    description: while nudging, a reference 8 px to the ball's side (so one way, not both)
    switch: {function: selector, by: {unit: nudge}, inputs: [0.0, {unit: side, scale: -8}]}
  distance:
    description: flippers' centre minus where the ball will reach their line (px)
    perception: distance
    reference: {unit: lean}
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
  axes:
    flip: {input: press, positive: RIGHT, negative: LEFT, dead_band: 0.5,
           dead_band_units: {wait: 0.5, nudge: -20.0}, press_rate_slow: 1}
    nudge: {input: nudge, positive: FIRE, dead_band: 0.5}
  launch: {action: DOWN, when: rest_present, every: 2, between: FIRE}
run:
  episodes: 1
  seed: 100
