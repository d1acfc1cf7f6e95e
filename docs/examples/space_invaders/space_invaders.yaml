# Space Invaders with two action axes: move the cannon under the nearest invader column, and
# fire while it is there. The two axes combine into one action (RIGHTFIRE, LEFTFIRE, FIRE, ...).
name: space_invaders
description: Aim under the nearest invader column and fire when aligned (example of a two-axis actuator).
env:
  id: ALE/SpaceInvaders-v5
  kwargs: {frameskip: 1, repeat_action_probability: 0.25}
perception:
  plugin: space_invaders
units:
  aim:
    description: horizontal distance from the cannon to where it should be; kept at 0
    perception: {signals: {cannon_x: 1.0, target_x: -1.0}}
    reference: 0
    gain: 0.5
    output: {function: limit, limit: [-1.0, 1.0]}
  move:
    description: signed press rate of the horizontal buttons, set by the aim unit
    perception: press_rate_horizontal
    reference: {unit: aim}
  aligned:
    description: how far inside the firing window (|cannon - invader| below 3 px) the cannon is
    perception: {signals: {cannon_x: 1.0, invader_x: -1.0}, transform: abs}
    reference: 3
actuator:
  axes:
    horizontal: {input: move, positive: RIGHT, negative: LEFT, dead_band: 0.05, press_rate_slow: 3}
    fire: {input: aligned, positive: FIRE, press_limit: 3}
  launch: {enabled: false}
run:
  episodes: 1
  seed: 0
  noop_max: 30
