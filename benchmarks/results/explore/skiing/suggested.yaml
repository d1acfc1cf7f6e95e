# Suggested by `pct explore ALE/Skiing-v5`: a START, check every number against
# the report's pictures (regions come from a short scripted run).
# chosen by a trial game (scores: target -9013, to-low -19969, to-high -19969)
name: skiing-objects
description: ALE/Skiing-v5 from YAML only, with the generic objects perception.
env:
  id: ALE/Skiing-v5
  kwargs: {frameskip: 1, repeat_action_probability: 0.0, obs_type: grayscale}
# the player by controllability: the object of colours [[214, 92, 92]] responded in 60% of the 5 probes that answered (of 6), alone in 60%; margin +50% of the votes over [[214, 214, 214]]
perception:
  plugin: objects
  params:
    player: player
    axis: x
    target: target
    objects:
      # the player's colours are its own in the whole frame: searched everywhere (it may change ends)
      player: {colours: [128], rows: [0, 210], columns: [0, 160]}
      target: {colours: [0], rows: [23, 40], columns: [8, 152], pick: nearest, band: 2}
      # widen the target's region to the whole field it can be in: the
      # scripted run saw only part of its path
units:
  distance:
    description: player minus where the target will cross its line (px); kept at 0
    perception: distance
    reference: 0
    gain: 0.5
    output: {function: proportional, limit: [-12.0, 12.0]}
  direction:
    description: the player's velocity along its axis (px per step)
    perception: player_v
    reference: {unit: distance}
    gain: 2.0
    output: {function: proportional, limit: [-24.0, 24.0]}
  position:
    description: the player's position error, with its velocity (px)
    perception: distance
    reference: {unit: direction}
    gain: 0.16
    output: {function: proportional, limit: [-2, 2]}
  press:
    description: signed button-press rate (-1 full negative .. +1 full positive)
    perception: press_rate
    reference: {unit: position}
    gain: 1.0
    output: {function: proportional}
# the player's top speed in the scripted run: 1 px per frame
actuator:
  input: press
  positive: LEFT   # moves the player towards +x
  negative: RIGHT   # towards -x
  dead_band: 0.5
  press_rate_slow: 1
run:
  episodes: 1
  seed: 0
