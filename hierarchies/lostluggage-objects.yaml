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
# The tree is the paper's four levels, as for Breakout and Pong (tests/test_tree_shape.py), on
# the generic signals: distance (travellers minus where the suitcase will reach them), player_v,
# press_rate. With e = -distance the drive is position.gain * (2 e - 2 player_v) - press_rate:
# one press moves the travellers 4 px and press_rate_slow 1 makes press_rate the last press, so
# with position.gain 1/11 and the dead band 0.5 the tree presses while the travellers, counting
# their velocity, are more than 2.75 px from the target. The score is sensitive to these numbers
# (docs/results.md). Misses: a suitcase falling along a wall, where the travellers cannot get it
# between them, and two suitcases landing far apart at nearly the same time.
name: lostluggage-objects
description: The travellers catch the lowest falling suitcase where it will reach them.
env:
  frameskips: [1, 4]
  id: ALE/LostLuggage-v5
  kwargs: {frameskip: 1, repeat_action_probability: 0.0, obs_type: grayscale}
perception:
  plugin: objects
  params:
    velocity_unit: frame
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
    description: player minus where the target will reach its line (px); kept at 0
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
    description: player minus target (px)
    perception: distance
    reference: {unit: direction}
    gain: 0.0909
    output: {function: proportional, limit: [-2.0, 2.0]}
  press:
    description: signed button-press rate (-1 full LEFT .. +1 full RIGHT)
    perception: press_rate
    reference: {unit: position}
    gain: 1.0
    output: {function: proportional}
actuator:
  input: press
  positive: RIGHT
  negative: LEFT
  dead_band: 0.5
  press_rate_slow: 1
run:
  episodes: 1
  seed: 0
