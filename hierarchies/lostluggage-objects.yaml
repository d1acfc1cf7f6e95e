# Lost Luggage from YAML only: the generic `objects` perception (no game plugin).
name: lostluggage-objects
description: The travellers catch the lowest falling suitcase where it will reach them.
env:
  id: ALE/LostLuggage-v5
  kwargs: {frameskip: 1, repeat_action_probability: 0.0, obs_type: grayscale}
perception:
  plugin: objects
  params:
    player: travellers
    axis: x
    target: suitcase
    objects:
      travellers: {colours: [73], rows: [140, 172], columns: [12, 148]}
      suitcase: {not_colours: [200], rows: [57, 153], columns: [12, 148], pick: nearest,
                 band: 8, split_wider: 10}
units:
  distance:
    description: travellers minus where the lowest suitcase will reach them (px); kept at 0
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
run:
  episodes: 1
  seed: 0
