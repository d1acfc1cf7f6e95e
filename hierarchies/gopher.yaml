# Gopher from YAML only (generic `objects` perception). The farmer (blue trousers 84, 92, 214)
# walks the surface at 1 px per frame; the gopher (72, 44, 0) runs in its tunnels below or
# comes up to the carrots. The tree keeps the farmer over the gopher; a fire axis swings the
# shovel every other frame (fills holes, bonks the gopher; after a lost carrot the game waits
# for a swing). Paper 9412, machado 3895 (30 episodes, seeds 0-29).
name: gopher
description: Keep the farmer over the gopher and swing the shovel there.
env:
  id: ALE/Gopher-v5
  frameskips: [1, 4]
  kwargs: {frameskip: 1, repeat_action_probability: 0.0}
perception:
  plugin: objects
  params:
    player: farmer
    axis: x
    target: gopher
    velocity_unit: frame
    objects:
      farmer: {colours: [[84, 92, 214]], rows: [96, 146], columns: [0, 160]}
      gopher: {colours: [[72, 44, 0]], rows: [100, 200], columns: [0, 160], max_size: 40}
units:
  aligned:
    description: +1 while the farmer is within 200 px of the gopher, i.e. always (swing)
    switch: {compare: {signals: {distance: 1.0}, transform: abs}, below: 200}
  distance:
    description: farmer minus the gopher's column (px); kept at 0
    perception: distance
    reference: 0
    gain: 0.5
    output: {function: proportional, limit: [-12.0, 12.0]}
  direction:
    description: the farmer's velocity (px per frame)
    perception: player_v
    reference: {unit: distance}
    gain: 2.0
    output: {function: proportional, limit: [-24.0, 24.0]}
  position:
    description: farmer minus the gopher's column (px)
    perception: distance
    reference: {unit: direction}
    gain: 0.5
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
