# A two-unit hierarchy for Kaboom!: keep the buckets under the lowest bomb.
name: kaboom
description: Buckets follow the lowest falling bomb (example of a third-party game plugin).
env:
  id: ALE/Kaboom-v5
  kwargs: {frameskip: 1, repeat_action_probability: 0.0}
perception:
  plugin: kaboom
units:
  distance:
    description: horizontal distance from the buckets to the lowest bomb; kept at 0
    perception: {signals: {bucket_x: 1.0, bomb_x: -1.0}}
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
run:
  episodes: 1
  seed: 0
