# Lost Luggage from YAML only: the generic `objects` perception (no game plugin).
#
# Suitcases fly out of the carousel and fall across a sand field (gray level 200 in grayscale
# frames); the two travellers (gray 73) catch them between them. `pct explore
# ALE/LostLuggage-v5 --noops 700` found the colours, the rows (the travellers at 153-169 until
# UP/DOWN moves them; this tree only presses RIGHT/LEFT) and their speed: 4 px per frame, no lag.
# The suitcase followed is the lowest (pick: nearest, a band of 8 rows, split when two lie side
# by side); where it will reach the travellers' top row is predicted from its velocity with
# reflections off the field's sides. No launch: the game starts by itself.
#
# The tree is Kaboom's two levels with the output limit +-2 (see docs/plugins.md, "Why this
# hierarchy stalls"). Misses: a suitcase falling at a wall, where the travellers cannot get it
# between them, and two suitcases landing far apart at nearly the same time.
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
    velocity_steps: 2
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
    output: {function: limit, limit: [-2.0, 2.0]}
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
