# Name This Game from YAML only (generic `objects` perception); below human level (not in bench).
# The diver (92, 186, 92) swims the bottom at 1 px per frame under the lowest tentacle tip (black)
# and shoots every other frame; a shark (170, 170, 170, blobs of 62+ px: not the 1 px air line)
# seen below row 85 turns the reference to 30 frames ahead of it (it swims 2 px per frame).
# Seeds 100+: paper 5510 (3 episodes), machado 4638 (6); the deaths watched were all the shark.
name: namethisgame
description: Keep the diver under the lowest tentacle tip, or ahead of a low shark, and shoot.
env:
  id: ALE/NameThisGame-v5
  frameskips: [1, 4]
  kwargs: {frameskip: 1, repeat_action_probability: 0.0}
perception:
  plugin: objects
  params:
    player: diver
    axis: x
    target: tip
    velocity_unit: frame
    detector: numba
    objects:
      diver: {colours: [[92, 186, 92]], rows: [135, 156], columns: [0, 160], pick: largest}
      shark: {colours: [[170, 170, 170]], rows: [85, 156], columns: [0, 160], min_area: 62}
      tip: {colours: [[0, 0, 0]], rows: [60, 138], columns: [8, 152], pick: nearest, band: 4}
units:
  fire:
    description: always +1 (shoot every other frame)
    perception: 0
    reference: 1
    output: sign
  hunt:
    description: diver minus tip wanted (px), 0, or 30 frames ahead of a low shark while seen
    perception: shark_present
    reference: 0
    output:
      function: selector
      by: {signals: {shark_present: 1.0}}
      inputs: [0.0, {signals: {shark_x: 1.0, shark_vx: 30.0, target_pos: -1.0}}]
  distance:
    description: diver minus the tip's column (px); kept at the hunt's offset
    perception: distance
    reference: {unit: hunt}
    gain: 0.5
    output: {function: proportional, limit: [-12.0, 12.0]}
  direction:
    description: the diver's velocity (px per frame)
    perception: player_v
    reference: {unit: distance}
    gain: 2.0
    output: {function: proportional, limit: [-24.0, 24.0]}
  position:
    description: diver minus the tip's column (px)
    perception: distance
    reference: {units: {direction: 1.0, hunt: 1.0}}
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
    fire: {input: fire, positive: FIRE, dead_band: 0.5, press_limit: 2}
  launch: {enabled: false}
run:
  episodes: 1
  seed: 0
