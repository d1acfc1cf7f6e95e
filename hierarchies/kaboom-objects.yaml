# Kaboom! from YAML only: the generic `objects` perception (no game plugin).
#
# The field is plain green (82, 126, 45): the buckets are whatever is not field green in their
# rows, the bombs whatever is not field green above them (rows 53-145, below the bomber); the
# bomb picked is the one nearest the buckets (the lowest), its band 8 rows tall. A screen flash
# (a bomb hit the ground) makes a box wider than 40 px: ignored. `pct explore ALE/Kaboom-v5`
# found the rows, the colours and the buckets' top speed (about 5.5 px per frame).
#
# The tree is the example plugin's two levels (docs/plugins.md), with one change: the distance
# unit's output limit is +-2, not +-1, so that at full speed the drive (reference - press_rate)
# stays above the dead band instead of stalling into R, R, ..., NOOP as press_rate nears 1.
# FIRE starts a wave while no bomb is seen.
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
      buckets: {not_colours: [[82, 126, 45]], rows: [146, 176], columns: [8, 152], max_size: 40}
      bomb: {not_colours: [[82, 126, 45]], rows: [53, 146], columns: [8, 152], pick: nearest,
             band: 8, max_size: 40}
units:
  distance:
    description: buckets minus where the lowest bomb will reach them (px); kept at 0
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
  launch: {action: FIRE, when: bomb_absent, every: 2}
run:
  episodes: 1
  seed: 0
