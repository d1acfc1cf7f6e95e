# Suggested by `pct explore ALE/Boxing-v5`: a START, check every number against
# the report's pictures (regions come from a short scripted run).
# chosen by a trial game (scores: target -18, target+fire -26, target+launch -18, target+both -18, target+both+fire -4, target+beside -18, target+beside+fire -1, opponent 0, opponent+fire -2, opponent+both 0, opponent+both+fire -1, opponent+beside -21, opponent+beside+fire 10, to-low -10, to-low+fire -8, to-high -18, to-high+fire -26, target@x -30, target+fire@x -30, target+launch@x -28, opponent@x -77, opponent+fire@x -21, to-low@x -16, to-low+fire@x -16, to-high@x -70, to-high+fire@x -20)
name: boxing-objects
description: ALE/Boxing-v5 from YAML only, with the generic objects perception.
env:
  id: ALE/Boxing-v5
  kwargs: {frameskip: 1, repeat_action_probability: 0.0, obs_type: grayscale}
# the player by controllability: the object of colours [[214, 214, 214]] responded in 100% of the 48 probes that answered (of 51), alone in 100%; margin +100% of the votes over no other object
perception:
  plugin: objects
  params:
    player: player
    axis: y
    target: target
    objects:
      # the player's colours are its own in the whole frame: searched everywhere (it may change ends)
      player: {colours: [214], rows: [12, 210], columns: [0, 160]}
      target: {colours: [0], rows: [12, 210], columns: [8, 160], pick: nearest, band: 14}
# both axes: the shared tree meets the opponent along y, the across_ units along x, 11 px and 17 px off it on the side the player is, FIRE pressed every other step
units:
  side_x:
    description: 17 px times the side the player is of the target along x (+1 after it, -1 before)
    perception: {signals: {player_x: -1.0, target_x: 1.0}, transform: sign}
    reference: 0
    gain: 17
    output: {function: proportional}
  side_y:
    description: 11 px times the side the player is of the target along y (+1 after it, -1 before)
    perception: {signals: {player_y: -1.0, target_y: 1.0}, transform: sign}
    reference: 0
    gain: 11
    output: {function: proportional}
  across_distance:
    description: player minus target along x (px); kept at side_x
    perception: {signals: {player_x: 1.0, target_x: -1.0}}
    reference: {unit: side_x}
    gain: 0.5
    output: {function: proportional, limit: [-12.0, 12.0]}
  across_direction:
    description: the player's velocity along x (px per step)
    perception: player_vx
    reference: {unit: across_distance}
    gain: 2.0
    output: {function: proportional, limit: [-24.0, 24.0]}
  across_position:
    description: the player's position error along x, with its velocity
    perception: {signals: {player_x: 1.0, target_x: -1.0}}
    reference: {units: {across_direction: 1.0, side_x: 1.0}}
    gain: 0.16
    output: {function: proportional, limit: [-2, 2]}
  across_press:
    description: signed press rate along x
    perception: press_rate_x
    reference: {unit: across_position}
    gain: 1.0
    output: {function: proportional}
  fire:
    description: always wants FIRE (pressed every other step)
    perception: 0
    reference: 1
    gain: 1.0
    output: {function: proportional}
  distance:
    description: player minus where the target will cross its line (px); kept at 0
    perception: distance
    reference: {unit: side_y}
    gain: 0.5
    output: {function: proportional, limit: [-12.0, 12.0]}
  direction:
    description: the player's velocity along its axis (px per step)
    perception: player_v
    reference: {unit: distance}
    gain: 2.0
    output: {function: proportional, limit: [-24.0, 24.0]}
  position:
    description: the player's position error, with its velocity (px)
    perception: distance
    reference: {units: {direction: 1.0, side_y: 1.0}}
    gain: 0.16
    output: {function: proportional, limit: [-2, 2]}
  press:
    description: signed button-press rate (-1 full negative .. +1 full positive)
    perception: press_rate
    reference: {unit: position}
    gain: 1.0
    output: {function: proportional}
# the player's top speed in the scripted run: 1 px per frame
actuator:
  axes:
    y: {input: press, positive: DOWN, negative: UP, dead_band: 0.5, press_rate_slow: 1}
    x: {input: across_press, positive: RIGHT, negative: LEFT, dead_band: 0.5, press_rate_slow: 1}
    fire: {input: fire, positive: FIRE, press_limit: 2}
run:
  episodes: 1
  seed: 0
