# Bowling from YAML only (generic `objects` perception). Game 1 (curve ball): the bowler starts
# at the bottom of the approach, FIRE rolls the ball straight along the lane, and one UP (or
# DOWN) press while it rolls curves it. The ball is the lane's dark blue (45, 50, 184) left of
# the pins; the tree keeps its row until it passes the hook column, then asks for the top of
# the lane, so one UP press curves it into the pocket. FIRE while the ball is in the hand.
name: bowling
description: Roll from the bottom of the approach and curve the ball up into the pocket.
env:
  id: ALE/Bowling-v5
  frameskips: [1, 4]
  kwargs: {frameskip: 1, repeat_action_probability: 0.0}
perception:
  plugin: objects
  params:
    player: ball
    axis: y
    velocity_unit: frame
    objects:
      ball: {colours: [[45, 50, 184]], rows: [106, 171], columns: [8, 118], pick: leftmost, band: 6,
             max_jump: 4.5}
units:
  throw:
    description: +1 while the ball is in the hand (left of column 30, not returning), to press FIRE
    perception: {signals: {ball_x: 1.0, ball_vx: -20.0}}
    reference: 30
    output: sign
  hook:
    description: +1 until the rolling ball (0.5 px per frame) passes column 68, then -1 (curve now)
    perception: {signals: {ball_x: 1.0, ball_vx: 100.0}}
    reference: 118
    output: sign
  distance:
    description: ball row minus the row wanted (px), 154.5 while straight, 114.5 past the hook
    perception: player_pos
    reference: {value: 134.5, units: {hook: 20.0}}
    gain: 0.5
    output: {function: proportional, limit: [-12.0, 12.0]}
  direction:
    description: the ball's vertical velocity (px per frame)
    perception: player_v
    reference: {unit: distance}
    gain: 2.0
    output: {function: proportional, limit: [-24.0, 24.0]}
  position:
    description: ball row relative to the row wanted (px)
    perception: player_pos
    reference: {value: 134.5, units: {direction: 1.0, hook: 20.0}}
    gain: 0.03
    output: {function: proportional, limit: [-2.0, 2.0]}
  press:
    description: signed press rate (-1 full UP .. +1 full DOWN)
    perception: press_rate_vertical
    reference: {unit: position}
    gain: 1.0
    output: {function: proportional}
actuator:
  axes:
    vertical: {input: press, positive: DOWN, negative: UP, dead_band: 1.0, press_rate_slow: 4}
    fire: {input: throw, positive: FIRE, dead_band: 0.5, press_limit: 2}
  launch: {enabled: false}
run:
  episodes: 1
  seed: 0
