# Suggested by `pct explore ALE/DemonAttack-v5`: a START, check every number against
# the report's pictures (regions come from a short scripted run).
# chosen by a trial game (scores: target 480, target+fire 640, opponent 0, opponent+fire 80, to-low 0, to-low+fire 140, to-high 0, to-high+fire 70)
name: demonattack-objects
description: ALE/DemonAttack-v5 from YAML only, with the generic objects perception.
env:
  id: ALE/DemonAttack-v5
  kwargs: {frameskip: 1, repeat_action_probability: 0.0, obs_type: grayscale}
# the player by controllability: the object of colours [[212, 140, 252], [184, 70, 162]] responded in 100% of the 15 probes that answered (of 15), alone in 80%; margin +83% of the votes over [[84, 92, 214]]
perception:
  plugin: objects
  params:
    player: player
    axis: x
    target: target
    objects:
      player: {colours: [174], rows: [167, 188], columns: [0, 160]}
      target: {colours: [174], rows: [20, 169], columns: [0, 160], pick: nearest, band: 8}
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
  positive: RIGHTFIRE   # moves the player towards +x
  negative: LEFTFIRE   # towards -x
  dead_band: 0.5
  press_rate_slow: 1
  launch: {action: FIRE, when: target_absent, every: 2}   # the target appeared after FIRE
run:
  episodes: 1
  seed: 0
