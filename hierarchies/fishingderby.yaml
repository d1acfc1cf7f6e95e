# Fishing Derby from YAML only: the generic `objects` perception (no game plugin).
# Our (left) line is green above the water: its column is the hook's. The tree moves it along
# x onto the fish of the deepest row (worth 6); `depth` keeps the lowest yellow pixel under the
# rod (the hook, or that fish) at row 169, just below the fish. Line reach: x 31-75 only.
name: fishingderby
description: The hook follows the fish of the deepest row, at its depth.
env:
  id: ALE/FishingDerby-v5
  frameskips: [1, 4]
  kwargs: {repeat_action_probability: 0.0, frameskip: 1}
perception:
  plugin: objects
  params:
    player: line
    axis: x
    target: fish
    velocity_unit: frame
    objects:
      line: {colours: [[72, 160, 72]], rows: [40, 70], columns: [10, 125]}
      fish: {colours: [[232, 232, 74]], rows: [160, 172], columns: [20, 132]}
      hook: {colours: [[232, 232, 74]], rows: [70, 190], columns: [28, 80], pick: lowest, band: 2}
units:
  depth:
    description: the hook's depth (lowest yellow under the rod), kept at the deepest fish row
    perception: hook_y
    reference: 169
    gain: 0.5
  distance:
    description: line minus the deepest fish (px); kept at 0
    perception: distance
    reference: 0
    gain: 0.5
    output: {function: proportional, limit: [-12.0, 12.0]}
  direction:
    description: the line's velocity along x (px per frame)
    perception: player_v
    reference: {unit: distance}
    gain: 2.0
    output: {function: proportional, limit: [-24.0, 24.0]}
  position:
    description: line minus fish (px)
    perception: distance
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
    vertical: {input: depth, positive: DOWN, negative: UP, dead_band: 0.5}
  launch: {enabled: false}
run:
  episodes: 1
  seed: 100
