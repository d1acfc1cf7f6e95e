# Demon Attack from YAML only (generic `objects` perception). The cannon (184, 70, 162) moves
# along the bottom at 1 px per frame; the target is the lowest demon (not black, not a bullet or
# spark colour), the bullet the lowest band of the demons' shots (252, 144, 144) below row 130.
# The tree keeps the cannon under the demon, or 22 px beside a low bullet within 20 px of it
# (the dodge units above the tree); a fire axis shoots while within 6 px of the demon.
name: demonattack
description: Keep the cannon under the lowest demon, fire there, and step aside from low bullets.
env:
  id: ALE/DemonAttack-v5
  frameskips: [1, 4]
  kwargs: {frameskip: 1, repeat_action_probability: 0.0}
perception:
  plugin: objects
  params:
    player: cannon
    axis: x
    target: demon
    velocity_unit: frame
    objects:
      cannon: {colours: [[184, 70, 162]], rows: [168, 188], columns: [0, 160]}
      demon: {not_colours: [[0, 0, 0], [252, 144, 144], [212, 140, 252], [104, 72, 198],
                            [127, 92, 213]], rows: [25, 166], columns: [0, 160], pick: nearest,
              band: 10, split_wider: 20, max_size: 40}
      bullet: {colours: [[252, 144, 144]], rows: [130, 186], columns: [0, 160], pick: lowest,
               band: 8}
units:
  side:
    description: +1 while the lowest falling bullet is left of the cannon, -1 while right
    switch: {compare: {signals: {cannon_x: 1.0, bullet_x: -1.0}}, above: 0}
  near:
    description: +1 while that bullet is within 20 px of the cannon's column, else -1
    switch: {compare: {signals: {cannon_x: 1.0, bullet_x: -1.0}, transform: abs}, below: 20}
  dodge:
    description: cannon minus demon wanted (px), 0, or 22 px beside a low bullet that is near
    perception: bullet_present
    reference: 0
    output:
      function: selector
      by: {units: {near: 0.3}, signals: {bullet_present: 0.6}, value: 0.1}
      inputs: [0.0, {signals: {bullet_x: 1.0, target_pos: -1.0}, units: {side: 22.0}}]
  aligned:
    description: +1 while the cannon is within 6 px of the demon's column (fire), else -1
    switch: {compare: {signals: {distance: 1.0}, transform: abs}, below: 6}
  distance:
    description: cannon minus the demon's column (px); kept at 0
    perception: distance
    reference: {unit: dodge}
    gain: 0.5
    output: {function: proportional, limit: [-12.0, 12.0]}
  direction:
    description: the cannon's velocity (px per frame)
    perception: player_v
    reference: {unit: distance}
    gain: 2.0
    output: {function: proportional, limit: [-24.0, 24.0]}
  position:
    description: cannon minus the demon's column (px)
    perception: distance
    reference: {units: {direction: 1.0, dodge: 1.0}}
    gain: 0.25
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
    fire: {input: aligned, positive: FIRE, dead_band: 0.5, press_limit: 2}
  launch: {enabled: false}
run:
  episodes: 1
  seed: 0
