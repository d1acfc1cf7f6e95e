# Kaboom! from YAML only: the generic `objects` perception (no game plugin).
name: kaboom-objects
description: Buckets follow the lowest falling bomb; perception by colour keys only.
env:
  id: ALE/Kaboom-v5
  kwargs: {frameskip: 1, repeat_action_probability: 0.0}
perception:
  plugin: objects
  params:
    player: buckets
    axis: x
    target: bomb
    objects:
      buckets: {colours: [[84, 92, 214]], rows: [146, 176], columns: [8, 152], max_size: 40}
      bomb: {not_colours: [[82, 126, 45]], rows: [53, 146], columns: [8, 152], pick: nearest,
             band: 8, max_size: 40}
units:
  distance:
    description: buckets minus where the lowest bomb will reach them (px); kept at 0
    perception: distance
    reference: 0
    gain: 0.5
    output: {function: limit, limit: [-1.0, 1.0]}
  press:
    description: signed button-press rate, set by the distance unit
    perception: press_rate
    reference: {unit: distance}
    gain: 1.0
actuator:
  positive: RIGHT
  negative: LEFT
  dead_band: 0.05
  press_rate_slow: 3
  launch: {action: FIRE, when: bomb_absent, every: 2}
run:
  episodes: 1
  seed: 0
