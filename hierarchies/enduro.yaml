# Enduro from YAML only: the generic `objects` perception (no game plugin).
# The car is the largest blob of its gray (the road's edges share it but are 1 px lines); the
# rival is the lowest thing on the road that is no background of any time of day and no gray.
# FIRE (accelerate) is held. `side` picks the side of the rival with more road (its column
# against the road's centre, the box of the edges ahead); the tree keeps the car 20 px that way (side 40: the tree settles at half its top reference).
name: enduro
description: Accelerates and steers the car past the nearest rival on the side with more road.
env:
  id: ALE/Enduro-v5
  frameskips: [1, 4]
  kwargs: {repeat_action_probability: 0.0, frameskip: 1}
perception:
  plugin: objects
  params:
    player: car
    axis: x
    target: rival
    velocity_unit: frame
    objects:
      car: {colours: [[192, 192, 192]], rows: [135, 156], columns: [8, 160], pick: largest,
            min_area: 40}
      rival: {not_colours: [[0, 0, 0], [0, 68, 0], [74, 74, 74], [236, 236, 236], [20, 60, 0],
                            [48, 56, 0], [192, 192, 192], [170, 170, 170], [142, 142, 142],
                            [111, 111, 111]],
              rows: [60, 156], columns: [8, 160], pick: nearest, band: 10, split_wider: 12}
      road: {colours: [[192, 192, 192], [170, 170, 170], [142, 142, 142], [111, 111, 111]],
             rows: [120, 134], columns: [8, 160]}
units:
  throttle:
    description: the accelerator (FIRE held)
    perception: 0
    reference: 1
    gain: 1.0
  side:
    description: the side of the rival with more road (+1 right of it, -1 left)
    switch: {compare: {signals: {road_x: 1.0, target_pos: -1.0}, bias: 0.1}, above: 0}
  distance:
    description: car minus where the rival will come down to it (px); kept 20 px to one side
    perception: distance
    reference: {units: {side: 40.0}}
    gain: 0.5
    output: {function: proportional, limit: [-12.0, 12.0]}
  direction:
    description: the car's velocity along x (px per frame)
    perception: player_v
    reference: {unit: distance}
    gain: 2.0
    output: {function: proportional, limit: [-24.0, 24.0]}
  position:
    description: car minus rival (px)
    perception: distance
    reference: {unit: direction}
    gain: 0.25
    output: {function: proportional, limit: [-2.0, 2.0]}
  press:
    description: signed press rate (-1 full LEFT .. +1 full RIGHT)
    perception: press_rate
    reference: {unit: position}
    gain: 1.0
    output: {function: proportional}
actuator:
  axes:
    horizontal: {input: press, positive: RIGHT, negative: LEFT, dead_band: 0.5, press_rate_slow: 1}
    fire: {input: throttle, positive: FIRE, dead_band: 0.5}
  launch: {enabled: false}
run:
  episodes: 1
  seed: 100
