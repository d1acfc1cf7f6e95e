# Suggested by `pct explore ALE/Tennis-v5`: a START, check every number against
# the report's pictures (regions come from a short scripted run).
# chosen by a trial game (scores: target 0, target+fire 0, target+launch -4, opponent 0, opponent+fire -11, to-low 0, to-low+fire -12, to-high 0, to-high+fire -12)
name: tennis-objects
description: ALE/Tennis-v5 from YAML only, with the generic objects perception.
env:
  id: ALE/Tennis-v5
  kwargs: {frameskip: 1, repeat_action_probability: 0.0, obs_type: grayscale}
# the player by controllability: the object of colours [[240, 128, 128]] responded in 100% of the 51 probes that answered (of 51), alone in 47%; margin +45% of the votes over [[117, 128, 240]]
perception:
  plugin: objects
  params:
    player: player
    axis: x
    target: target
    objects:
      player: {colours: [161], rows: [16, 55], columns: [41, 119]}
      target: {colours: [236, 74], rows: [53, 99], columns: [8, 160], pick: nearest, band: 2}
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
# the player's top speed in the scripted run: 2.375 px per frame
actuator:
  input: press
  positive: RIGHT   # moves the player towards +x
  negative: LEFT   # towards -x
  dead_band: 0.5
  press_rate_slow: 1
  launch: {action: FIRE, when: target_absent, every: 2}   # a try: the scripted run saw no launch
run:
  episodes: 1
  seed: 0
