# Suggested by `pct explore ALE/Pong-v5`: a START, check every number against
# the report's pictures (regions come from a short scripted run).
# chosen by a trial game (scores: target 0, target+fire 0, opponent -2, opponent+fire -7, to-low -20, to-low+fire -20, to-high -20, to-high+fire -20)
name: pong-objects
description: ALE/Pong-v5 from YAML only, with the generic objects perception.
env:
  id: ALE/Pong-v5
  kwargs: {frameskip: 1, repeat_action_probability: 0.0, obs_type: grayscale}
# the player by controllability: the object of colours [[92, 186, 92]] responded in 100% of the 12 probes that answered (of 15), alone in 100%; margin +100% of the votes over no other object
perception:
  plugin: objects
  params:
    player: player
    axis: y
    target: target
    objects:
      player: {colours: [147], rows: [0, 210], columns: [138, 146]}
      target: {colours: [236], rows: [34, 194], columns: [21, 140], pick: nearest, band: 2}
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
# the player's top speed in the scripted run: 5.5 px per frame
actuator:
  input: press
  positive: LEFT   # moves the player towards +y
  negative: RIGHT   # towards -y
  dead_band: 0.5
  press_rate_slow: 1
  launch: {action: FIRE, when: target_absent, every: 2}   # the target appeared after FIRE
run:
  episodes: 1
  seed: 0
