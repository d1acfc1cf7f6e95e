# Suggested by `pct explore ALE/Boxing-v5`: a START, check every number against
# the report's pictures (regions come from a short scripted run).
# chosen by a trial game (scores: target -18, target+fire -26, opponent 0, opponent+fire -2, to-low -10, to-low+fire -8, to-high -18, to-high+fire -26, target@x -30, target+fire@x -30, opponent@x -82, opponent+fire@x -21, to-low@x -6, to-low+fire@x -1, to-high@x -70, to-high+fire@x -20)
name: boxing-objects
description: ALE/Boxing-v5 from YAML only, with the generic objects perception.
env:
  id: ALE/Boxing-v5
  kwargs: {frameskip: 1, repeat_action_probability: 0.0, obs_type: grayscale}
# the player by controllability: the object of colours [[214, 214, 214]] responded in 100% of the 48 probes that answered (of 51), alone in 100%; margin +100% over no other object
perception:
  plugin: objects
  params:
    player: player
    axis: y
    target: target
    objects:
      # the player's colours are its own in the whole frame: searched everywhere (it may change ends)
      player: {colours: [214], rows: [12, 210], columns: [0, 160]}
      target: {colours: [0], rows: [12, 210], columns: [8, 160], pick: nearest, band: 14}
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
  positive: DOWN   # moves the player towards +y
  negative: UP   # towards -y
  dead_band: 0.5
  press_rate_slow: 1
run:
  episodes: 1
  seed: 0
