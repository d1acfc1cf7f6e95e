# Freeway from YAML only, on the generic `objects` perception (grayscale frames).
# The chicken (gray 233) walks up column 44-49; columns 48-51 hold it but not the yellow
# divider's dashes (44-47, 52-55). The target is the far pavement (gray 170, rows 15-23): a
# fixed goal, so the tree walks the chicken up to it; a crossing scores 1 and the chicken
# starts again at the bottom.
name: freeway
description: The chicken walks up to the far pavement; perception by colour keys only.
env:
  id: ALE/Freeway-v5
  frameskips: [1, 4]
  kwargs: {frameskip: 1, repeat_action_probability: 0.0, obs_type: grayscale}
perception:
  plugin: objects
  params:
    player: chicken
    axis: y
    target: goal
    velocity_unit: frame
    velocity_steps: 4
    objects:
      chicken: {colours: [233], rows: [15, 197], columns: [48, 52]}
      goal: {colours: [170], rows: [15, 24], columns: [48, 52]}
units:
  distance:
    description: chicken minus the far pavement (px, rows); kept at -16, beyond it
    perception: distance
    reference: -16
    gain: 0.5
    output: {function: proportional, limit: [-12.0, 12.0]}
  direction:
    description: the chicken's vertical velocity (px per frame, + down)
    perception: player_v
    reference: {unit: distance}
    gain: 2.0
    output: {function: proportional, limit: [-24.0, 24.0]}
  position:
    description: chicken minus the far pavement (px)
    perception: distance
    reference: {unit: direction}
    gain: 0.25
    output: {function: proportional, limit: [-2.0, 2.0]}
  press:
    description: signed button-press rate (-1 full UP .. +1 full DOWN)
    perception: press_rate
    reference: {unit: position}
    gain: 1.0
    output: {function: proportional}
actuator:
  input: press
  positive: DOWN
  negative: UP
  dead_band: 0.5
  press_rate_slow: 1
run:
  episodes: 1
  seed: 100
