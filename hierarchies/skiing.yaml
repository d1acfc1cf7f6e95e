# Skiing from YAML only, on the generic `objects` perception (grayscale frames).
# The skier (gray 128, rows 39-58) moves along x; the gates' blue flags (gray 85) scroll up to
# it; the target is the nearest gate, the box round both its flags (centre: the gate's middle).
# A press turns the skier one of 8 headings. `heading` reads it off the sprite (its height from
# which rows it fills, its lean from feet minus head) and feeds it back into position's reference.
name: skiing
description: The skier steers through the middle of the next gate; perception by colour keys only.
env:
  id: ALE/Skiing-v5
  frameskips: [1, 4]
  kwargs: {frameskip: 1, repeat_action_probability: 0.0, obs_type: grayscale}
perception:
  plugin: objects
  params:
    player: skier
    axis: x
    target: gate
    velocity_unit: frame
    velocity_steps: 4
    objects:
      skier: {colours: [128], rows: [30, 70], columns: [8, 152]}
      head: {colours: [128], rows: [30, 45], columns: [8, 152]}
      feet: {colours: [128], rows: [49, 62], columns: [8, 152]}
      crown: {colours: [128], rows: [39, 40], columns: [8, 152]}
      shins: {colours: [128], rows: [55, 58], columns: [8, 152]}
      tips: {colours: [128], rows: [58, 59], columns: [8, 152]}
      gate: {colours: [85], rows: [50, 185], columns: [8, 152], pick: nearest, band: 16}
units:
  heading:
    description: the skier's heading, -3.5 (left) .. +3.5 (right), from its sprite
    switch:
      function: selector
      by: {signals: {shins_present: -1.0, tips_present: -1.0, crown_present: 1.0}, value: 2.0}
      inputs:
        - {signals: {feet_x: -1.0, head_x: 1.0}}
        - {signals: {feet_x: -3.0, head_x: 3.0}}
        - {signals: {feet_x: -5.0, head_x: 5.0}}
        - {signals: {feet_x: -3.5, head_x: 3.5}}
  distance:
    description: skier minus the middle of the next gate (px); kept at 0
    perception: distance
    reference: 0
    gain: 0.02
    output: {function: proportional, limit: [-12.0, 12.0]}
  direction:
    description: the skier's sideways velocity (px per frame)
    perception: player_v
    reference: {unit: distance}
    gain: 20.0
    output: {function: proportional, limit: [-40.0, 40.0]}
  position:
    description: skier minus the middle of the gate (px), less the heading's share
    perception: distance
    reference: {units: {direction: 1.0, heading: -17.0}}
    gain: 0.05
    output: {function: proportional, limit: [-2.0, 2.0]}
  press:
    description: signed turn-press rate (-1 full LEFT .. +1 full RIGHT)
    perception: press_rate
    reference: {unit: position}
    gain: 1.0
    output: {function: proportional}
actuator:
  input: press
  positive: RIGHT
  negative: LEFT
  dead_band: 0.5
  press_rate_slow: 1
run:
  episodes: 1
  seed: 100
