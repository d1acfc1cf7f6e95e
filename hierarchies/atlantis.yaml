# Atlantis from YAML only (generic `objects` perception). Three fixed guns: FIRE shoots the
# centre one straight up, LEFTFIRE the left one up and right, RIGHTFIRE the right one up and left.
# A gun fires once per press (held fire shoots nothing): a volley timed in emulator frames, period
# 5 (centre, left, right, release, release), keeps all three shooting; at frameskip 4 it plays as
# centre, -, -, right, left. The tree follows the lowest ship; position's gain is 0 (the volley aims).
name: atlantis
description: Keep all three guns shooting in a press-release volley; the tree follows the lowest ship.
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
  volley_guns:
    description: the side guns in the volley, one value per frame (+1 left, -1 right, 0 release)
    perception: episode_frame
    reference: 0
    gain: -1.0
    output: {function: cycle, period: 1.0, values: [0.0, 1.0, -1.0, 0.0, 0.0]}
  volley_centre:
    description: the centre gun in the volley, one value per frame (1 fire, 0 not)
    perception: episode_frame
    reference: 0
    gain: -1.0
    output: {function: cycle, period: 1.0, values: [1.0, 0.0, 0.0, 0.0, 0.0]}
  distance:
    description: centre gun minus the lowest ship's column (px)
    perception: distance
    reference: 0
    gain: 0.5
    output: {function: proportional, limit: [-12.0, 12.0]}
  direction:
    description: the gun's velocity (0, the guns do not move)
    perception: player_v
    reference: {unit: distance}
    gain: 2.0
    output: {function: proportional, limit: [-24.0, 24.0]}
  position:
    description: centre gun minus the ship's column (px); off (gain 0), the volley aims
    perception: distance
    reference: {unit: direction}
    gain: 0.0
    output: {function: proportional, limit: [-2.0, 2.0]}
  press:
    description: signed press (-1 RIGHTFIRE .. +1 LEFTFIRE), the volley's side guns
    perception: press_rate_guns
    reference: {units: {position: 1.0, volley_guns: 2.0}}
    gain: 1.0
    output: {function: proportional}
actuator:
  axes:
    guns: {input: press, positive: LEFTFIRE, negative: RIGHTFIRE, dead_band: 1.0,
           press_rate_slow: 4}
    fire: {input: volley_centre, positive: FIRE, dead_band: 0.5}
  launch: {enabled: false}
run:
  episodes: 1
  seed: 0
