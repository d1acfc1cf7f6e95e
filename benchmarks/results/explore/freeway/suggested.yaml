# Suggested by `pct explore ALE/Freeway-v5`: a START, check every number against
# the report's pictures (regions come from a short scripted run).
# chosen by a trial game (scores: target 0, to-low 9, to-high 0)
name: freeway-objects
description: ALE/Freeway-v5 from YAML only, with the generic objects perception.
env:
  id: ALE/Freeway-v5
  kwargs: {frameskip: 1, repeat_action_probability: 0.0, obs_type: grayscale}
# the player by controllability: the object of colours [[170, 170, 170], [252, 252, 84]] responded in 100% of the 3 probes that answered (of 6), alone in 100%; margin +100% of the votes over no other object
# no target: the player is brought to 27 along y (the low end)
perception:
  plugin: objects
  params:
    player: player
    axis: y
    objects:
      player: {colours: [170], rows: [23, 186], columns: [42, 53]}
units:
  distance:
    description: the player's position (px), brought to 27
    perception: player_pos
    reference: 27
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
    perception: player_pos
    reference: {unit: direction, offset: 27}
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
