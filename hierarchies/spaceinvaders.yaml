# Space Invaders from YAML only (generic `objects` perception). The cannon (50, 132, 50) follows
# the lowest invader (134, 134, 29; one of the lowest row, split off its neighbours) and fires.
# The game reads the button on every other frame only, so FIRE every other frame can miss every
# read: FIRE is pressed two steps in three. Aiming only through the gaps between the shields
# scored half as much on the tuning seeds (the shields also cover the cannon).
name: spaceinvaders
description: The cannon stays under the lowest invader and fires.
env:
  id: ALE/SpaceInvaders-v5
  frameskips: [1, 4]
  kwargs: {frameskip: 1, repeat_action_probability: 0.0}
perception:
  plugin: objects
  params:
    player: cannon
    axis: x
    velocity_unit: frame
    objects:
      cannon: {colours: [[50, 132, 50]], rows: [185, 195], columns: [0, 160]}
      invader: {colours: [[134, 134, 29]], rows: [30, 185], columns: [0, 160], pick: lowest,
                band: 10, split_wider: 10}
units:
  fire:
    description: a constant 1, so FIRE two steps in three (the game reads the button every other frame)
    perception: 0
    reference: 1
  distance:
    description: cannon minus the lowest invader along x (px); kept at 0
    perception: {signals: {cannon_x: 1.0, invader_x: -1.0}}
    reference: 0
    gain: 0.5
    output: {function: proportional, limit: [-12.0, 12.0]}
  direction:
    description: the cannon's velocity (px per frame)
    perception: player_v
    reference: {unit: distance}
    gain: 2.0
    output: {function: proportional, limit: [-24.0, 24.0]}
  position:
    description: cannon minus the lowest invader (px)
    perception: {signals: {cannon_x: 1.0, invader_x: -1.0}}
    reference: {unit: direction}
    gain: 1.0
    output: {function: proportional, limit: [-2.0, 2.0]}
  press:
    description: signed press rate (-1 full LEFT .. +1 full RIGHT)
    perception: press_rate_horizontal
    reference: {unit: position}
    gain: 1.0
    output: {function: proportional}
actuator:
  axes:
    horizontal: {input: press, positive: RIGHT, negative: LEFT, dead_band: 0.5, press_rate_slow: 1}
    fire: {input: fire, positive: FIRE, dead_band: 0.5, press_limit: 3}
  launch: {enabled: false}
run:
  episodes: 1
  seed: 100
