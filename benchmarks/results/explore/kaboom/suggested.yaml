# Suggested by `pct explore ALE/Kaboom-v5`: a START, check every number against
# the report's pictures (regions come from a short scripted run).
# chosen by a trial game (scores: target 10, target+launch 934, to-low 2, to-high 0)
name: kaboom-objects
description: ALE/Kaboom-v5 from YAML only, with the generic objects perception.
env:
  id: ALE/Kaboom-v5
  kwargs: {frameskip: 1, repeat_action_probability: 0.0, obs_type: rgb}
  # rgb: some of the keyed colours share a gray level with another colour
# the player by controllability: the object of colours [[134, 134, 29], [162, 162, 42], [105, 105, 15], [84, 92, 214]] responded in 100% of the 6 probes that answered (of 9), alone in 100%; margin +100% of the votes over no other object
perception:
  plugin: objects
  params:
    player: player
    axis: x
    target: target
    objects:
      player: {colours: [[162, 162, 42], [105, 105, 15], [134, 134, 29], [84, 92, 214]], rows: [146, 190], columns: [0, 160]}
      target: {colours: [[142, 142, 142], [74, 74, 74], [111, 111, 111], [170, 170, 170], [0, 0, 0], [252, 144, 144]], rows: [63, 148], columns: [8, 152], pick: nearest, band: 13}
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
  positive: RIGHT   # moves the player towards +x
  negative: LEFT   # towards -x
  dead_band: 0.5
  press_rate_slow: 1
  launch: {action: FIRE, when: target_absent, every: 2}   # a try: the scripted run saw no launch
run:
  episodes: 1
  seed: 0
