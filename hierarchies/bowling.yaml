# Bowling from YAML only (generic `objects` perception). The ball rolls from the bottom of the
# lane; one UP press at column 68 curves it into the pocket. Whether the pins fall also depends on
# the emulator frame mod 5 at the release (invisible until they fall), so FIRE waits for a release
# 80 frames (16 x 5) after the last one, one 16-frame slot later after a first ball left pins.
# Tenth frame (ALE ends the game before bonus balls): 9 pins, then a gutter ball.
name: bowling
description: Curve every ball into the pocket, releasing it in step with the last strike.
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
             max_jump: 4.5, exclude: [[147, 171, 31, 40]]}
      pins: {colours: [[45, 50, 184]], rows: [115, 160], columns: [119, 137]}
      headpin: {colours: [[45, 50, 184]], rows: [136, 142], columns: [120, 124]}
      tenpin: {colours: [[45, 50, 184]], rows: [154, 159], columns: [132, 136]}
      tenth: {colours: [[45, 50, 184]], rows: [5, 19], columns: [20, 30]}
units:
  thrown:
    description: +1 from the release (the ball leaves the hand at column 36) until it is back
    switch: {compare: ball_x, above: 36}
  returning:
    description: +1 while the ball rolls back to the bowler (leftwards)
    switch: {compare: ball_vx, below: -0.3}
  released:
    description: the episode frame of the last release
    perception: 0
    output: {function: latch, trigger: {unit: thrown}, sample: {signal: episode_frame}}
  first:
    description: 1 if the last ball was a first ball (the head pin stood at its release)
    perception: 0
    output: {function: latch, trigger: {unit: thrown}, sample: {signal: headpin_present}}
  left:
    description: 1 if pins stood when the last ball came back
    perception: 0
    output: {function: latch, trigger: {unit: returning}, sample: {signal: pins_present}}
  missed:
    description: +1 if the last ball was a first ball that left pins (move the release a slot)
    perception: 0
    reference: {units: {first: 1.0, left: 1.0}, value: -1.5}
    output: sign
  slot:
    description: 1 in the 12 frames whose FIRE releases 80n (+16 after a miss) frames after the last
    perception: episode_frame
    reference: {units: {released: 1.0, missed: 8.0}, signals: {tenth_present: 16.0}, value: 38}
    gain: -1.0
    output: {function: cycle, values: [1, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0],
             period: 4}
  throw:
    description: +1 while the ball is in the hand (left of column 30, not returning)
    switch: {compare: {signals: {ball_x: 1.0, ball_vx: -20.0}}, below: 30}
  fire:
    description: FIRE while the ball is in the hand and the slot is open
    perception: 0
    reference: {units: {throw: 1.0, slot: 1.0}, value: -1.0}
  gutter:
    description: +1 for the second ball of the tenth frame (no head pin), which must knock nothing
    perception: 0
    reference: {signals: {tenth_present: 1.0, headpin_absent: 1.0}, value: -1.5}
    output: sign
  corner:
    description: +1 for a second ball at the 10 pin alone in the corner (not in the tenth frame)
    perception: 0
    reference: {signals: {tenpin_present: 1.0, headpin_absent: 1.0, tenth_present: -1.0},
                value: -1.5}
    output: sign
  lift:
    description: for the corner, 137.5 minus the ball-in-hand row (the bowler steps 4 px up, to 139.5)
    perception: player_pos
    reference: 137.5
    output: {function: selector, by: {units: {corner: 1.0, throw: 1.0}, value: -1.0},
             inputs: [0, drive]}
  hook:
    description: +1 until the ball passes column 68 (72 in the tenth; never for corner, gutter), then -1
    perception: {signals: {ball_x: 1.0, ball_vx: 100.0}}
    reference: {value: 618, units: {gutter: 250.0, corner: 250.0}, signals: {tenth_present: 4.0}}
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
    reference: {value: 134.5, units: {direction: 1.0, hook: 20.0, lift: 20.0}}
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
    fire: {input: fire, positive: FIRE, dead_band: 0.5, press_limit: 2}
  launch: {enabled: false}
run:
  episodes: 1
  seed: 0
