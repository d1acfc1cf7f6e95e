# Kaboom! from YAML only: the generic `objects` perception (no game plugin).
#
# Grayscale frames: the field is plain green (82, 126, 45), gray level 104. The buckets are
# whatever is not 104 in their rows, the bombs whatever is not 104 above them (rows 53-145,
# below the bomber); the bomb picked is the one nearest the buckets (the lowest), a band of 8
# rows. A screen flash (a bomb hit the ground) makes a box wider than 40 px: ignored. Why gray:
# a blue (84, 92, 214) band that moves with the buckets on rows 141-145 has the field's gray
# level, so in grayscale it cannot be mistaken for the lowest bomb (in RGB the bomb region must
# stop at row 140, and the bombs are then seen 6 rows later: 1701 points instead of 2672 with
# the two-level tree). `pct explore ALE/Kaboom-v5` found the colours, their gray levels and the
# buckets' top speed (about 5.5 px per frame, a lag of 1-3 frames).
#
# The tree is the paper's four levels, as for Breakout and Pong, on the generic signals
# distance, player_v and press_rate; with e = -distance the drive is
# position.gain * (2 e - 2 player_v) - press_rate, so with position.gain 0.16 and the dead band
# 0.5 the tree presses while the buckets, counting their velocity, are more than 1.6 px from the
# bomb. FIRE starts a wave while no bomb is seen.
name: kaboom-objects
description: Buckets follow the lowest falling bomb; perception by colour keys only.
env:
  frameskips: [1, 4]
  id: ALE/Kaboom-v5
  kwargs: {frameskip: 1, repeat_action_probability: 0.0, obs_type: grayscale}
perception:
  plugin: objects
  params:
    velocity_unit: frame
    player: buckets
    axis: x
    target: bomb
    objects:
      buckets: {not_colours: [104], rows: [146, 176], columns: [8, 152], max_size: 40}
      bomb: {not_colours: [104], rows: [53, 146], columns: [8, 152], pick: nearest,
             band: 8, max_size: 40}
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
    gain: 0.16
    output: {function: proportional, limit: [-2, 2]}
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
  launch: {action: FIRE, when: bomb_absent, every: 2}
run:
  episodes: 1
  seed: 0
