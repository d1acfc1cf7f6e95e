# River Raid from YAML only: the generic `objects` perception (no game plugin).
# The plane (yellow; its lowest 10 rows, so not its missile) flies up a blue river, FIRE every
# other frame. The target is the lowest ship, helicopter, jet, fuel depot or bridge, by colour
# (not the houses and trees on the banks); `aim` keeps the plane within 20 px of the centre of
# the water just ahead, and the tree puts it under the target's column inside that band.
name: riverraid
description: The plane flies under the nearest thing ahead and shoots it.
env:
  id: ALE/Riverraid-v5
  frameskips: [1, 4]
  kwargs: {repeat_action_probability: 0.0, frameskip: 1}
perception:
  plugin: objects
  params:
    player: plane
    axis: x
    target: enemy
    velocity_unit: frame
    objects:
      plane: {colours: [[232, 232, 74]], rows: [140, 162], columns: [8, 160], pick: lowest,
              band: 10, max_size: 14}
      enemy: {colours: [[214, 92, 92], [163, 57, 21], [84, 160, 197], [0, 64, 48], [0, 0, 148],
                        [210, 164, 74], [162, 98, 33], [24, 59, 157]],
              rows: [2, 140], columns: [8, 160], pick: nearest, band: 10, split_wider: 12}
      water: {colours: [[45, 50, 184]], rows: [118, 140], columns: [8, 160]}
units:
  shoot:
    description: the gun, FIRE pressed (released every other step)
    perception: 0
    reference: 1
    gain: 1.0
  aim:
    description: where to fly, from the water's centre ahead (px); the target's column, clipped
    perception: {signals: {enemy_x: 1.0, water_x: -1.0}}
    reference: 0
    gain: -1.0
    output: {function: proportional, limit: [-20.0, 20.0]}
  distance:
    description: plane minus target (px); kept at the aim's column minus the target's
    perception: {signals: {plane_x: 1.0, enemy_x: -1.0}}
    reference: {units: {aim: 1.0}, signals: {water_x: 1.0, enemy_x: -1.0}}
    gain: 0.5
    output: {function: proportional, limit: [-12.0, 12.0]}
  direction:
    description: the plane's velocity along x (px per frame)
    perception: player_v
    reference: {unit: distance}
    gain: 2.0
    output: {function: proportional, limit: [-24.0, 24.0]}
  position:
    description: plane minus target (px)
    perception: {signals: {plane_x: 1.0, enemy_x: -1.0}}
    reference: {unit: direction}
    gain: 0.25
    output: {function: proportional, limit: [-2.0, 2.0]}
  press:
    description: signed press rate (-1 full LEFT .. +1 full RIGHT)
    perception: press_rate
    reference: {unit: position}
    gain: 1.0
    output: {function: proportional}
actuator:
  axes:
    horizontal: {input: press, positive: RIGHT, negative: LEFT, dead_band: 0.5, press_rate_slow: 1}
    fire: {input: shoot, positive: FIRE, dead_band: 0.5, press_limit: 2}
  launch: {enabled: false}
run:
  episodes: 1
  seed: 100
