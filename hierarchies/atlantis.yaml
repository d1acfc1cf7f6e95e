# Atlantis from YAML only (generic `objects` perception). Three fixed guns: FIRE shoots the
# centre one straight up (x 75), LEFTFIRE the left one up and right, RIGHTFIRE the right one up
# and left. The target is the lowest ship in the three lanes (rows 17-70). The tree's reference
# scans +-40 px about it every 4 steps, so both side guns' diagonal fire lines sweep across it
# (biased towards its side); a fire axis shoots the centre gun while it is within 15 px of it.
name: atlantis
description: Sweep the side guns' fire across the lowest ship, the centre gun when it is above it.
env:
  id: ALE/Atlantis-v5
  frameskips: [1, 4]
  kwargs: {frameskip: 1, repeat_action_probability: 0.0}
perception:
  plugin: objects
  params:
    player: gun
    axis: x
    target: ship
    line: 112
    velocity_unit: frame
    objects:
      gun: {colours: [[227, 151, 89]], rows: [114, 120], columns: [66, 86]}
      ship: {not_colours: [[0, 0, 0]], rows: [17, 71], columns: [0, 160], pick: lowest,
             band: 10, split_wider: 17, max_size: 24}
units:
  sweep:
    description: the scan, -1 and +1 in turn every 4 steps (times 40 px in the tree)
    perception: episode_step
    reference: 0
    gain: -1.0
    output: {function: cycle, period: 4.0, values: [-1.0, 1.0]}
  centre:
    description: +1 while the ship is within 15 px of the centre gun (fire it), else -1
    switch: {compare: {signals: {distance: 1.0}, transform: abs}, below: 15}
  distance:
    description: centre gun minus the ship's column (px), against the scan offset
    perception: distance
    reference: {units: {sweep: 40}}
    gain: 0.5
    output: {function: proportional, limit: [-12.0, 12.0]}
  direction:
    description: the gun's velocity (0, the guns do not move)
    perception: player_v
    reference: {unit: distance}
    gain: 2.0
    output: {function: proportional, limit: [-24.0, 24.0]}
  position:
    description: centre gun minus the ship's column (px)
    perception: distance
    reference: {units: {direction: 1.0, sweep: 40}}
    gain: 0.0333
    output: {function: proportional, limit: [-2.0, 2.0]}
  press:
    description: signed press rate (-1 full RIGHTFIRE .. +1 full LEFTFIRE)
    perception: press_rate_guns
    reference: {unit: position}
    gain: 1.0
    output: {function: proportional}
actuator:
  axes:
    guns: {input: press, positive: LEFTFIRE, negative: RIGHTFIRE, dead_band: 1.0, press_limit: 2,
           press_rate_slow: 1}
    fire: {input: centre, positive: FIRE, dead_band: 0.5, press_limit: 2}
  launch: {enabled: false}
run:
  episodes: 1
  seed: 0
