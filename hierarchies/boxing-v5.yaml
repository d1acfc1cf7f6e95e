# Boxing at frameskip 4 (the machado protocol), YAML only, on `objects` (grayscale frames).
# Our boxer is white (gray 214), the opponent black (gray 0), both inside the ropes (rows
# 36-177, columns 30-129; the scores above are outside). The tree lines our boxer up with the
# opponent along y, 10 px below it (`level`: a glove meets the head); `side` and `gap` hold the
# boxers a punch apart along x (a second axis); `punch` presses FIRE one step in four (a third).
name: boxing-v5
description: The white boxer stands a punch from the opponent, glove level with its head, and punches.
env:
  id: ALE/Boxing-v5
  frameskips: [4]
  kwargs: {frameskip: 1, repeat_action_probability: 0.0, obs_type: grayscale}
perception:
  plugin: objects
  params:
    player: boxer
    axis: y
    target: opponent
    velocity_unit: frame
    velocity_steps: 4
    objects:
      boxer: {colours: [214], rows: [36, 178], columns: [30, 130]}
      opponent: {colours: [0], rows: [36, 178], columns: [30, 130]}
units:
  side:
    description: +1 while our boxer is right of the opponent, -1 while left
    perception: {signals: {boxer_x: 1.0, opponent_x: -1.0}, transform: sign}
    reference: 0
    gain: -1.0
  gap:
    description: our boxer's x minus the opponent's (px); kept at a punch's reach on its side
    perception: {signals: {boxer_x: 1.0, opponent_x: -1.0}}
    reference: {units: {side: 20.0}}
    gain: 0.5
    output: {function: proportional, limit: [-2.0, 2.0]}
  punch:
    description: FIRE on one step in four (a punch takes a few frames; a held button is one)
    perception: {signals: {episode_step: 1.0}}
    reference: 0
    gain: -1.0
    output: {function: cycle, values: [1, 0, 0, 0], period: 1}
  level:
    description: how far below the opponent our boxer stands (px); glove to head, not head to head
    perception: 0
    reference: 10
  distance:
    description: our boxer minus the opponent along y (px); kept at 0
    perception: distance
    reference: {unit: level}
    gain: 0.5
    output: {function: proportional, limit: [-12.0, 12.0]}
  direction:
    description: our boxer's vertical velocity (px per frame, + down)
    perception: player_v
    reference: {unit: distance}
    gain: 2.0
    output: {function: proportional, limit: [-24.0, 24.0]}
  position:
    description: our boxer minus the opponent along y (px)
    perception: distance
    reference: {units: {direction: 1.0, level: 1.0}}
    gain: 0.25
    output: {function: proportional, limit: [-2.0, 2.0]}
  press:
    description: signed vertical press rate (-1 full UP .. +1 full DOWN)
    perception: press_rate
    reference: {unit: position}
    gain: 1.0
    output: {function: proportional}
actuator:
  axes:
    vertical: {input: press, positive: DOWN, negative: UP, dead_band: 0.5, press_rate_slow: 1}
    horizontal: {input: gap, positive: RIGHT, negative: LEFT, dead_band: 0.5}
    fire: {input: punch, positive: FIRE, dead_band: 0.5}
  launch: {enabled: false}
run:
  episodes: 1
  seed: 100
