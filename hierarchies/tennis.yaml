# Tennis from YAML only (generic `objects` perception, grayscale). We are pink (gray 161), as are
# our half's side lines: blobs under 75 px are not the player. Returns are automatic; where the
# ball meets the racket sets the angle: `aim` keeps the ball 9 px left of our box centre right of
# column 80 (angled back cross-court) and 1 px right of it on the left. The box jumps 4 px when the
# racket changes hands, so `direction` has gain 0 and `position` presses on the sign; FIRE serves.
name: tennis
description: The player meets the ball at the racket's edge that angles the return cross-court.
env:
  id: ALE/Tennis-v5
  frameskips: [1, 4]
  kwargs: {frameskip: 1, repeat_action_probability: 0.0, obs_type: grayscale}
perception:
  plugin: objects
  params:
    player: player
    axis: x
    velocity_unit: frame
    objects:
      player: {colours: [161], rows: [14, 192], columns: [0, 160], min_area: 75}
      ball: {colours: [236], rows: [14, 192], columns: [0, 160]}
units:
  serve:
    description: a constant 1, so FIRE is pressed every other step (it serves; returns are automatic)
    perception: 0
    reference: 1
  side:
    description: +1 while the ball is right of column 80, -1 left of it
    switch: {compare: {signals: {ball_x: 1.0}}, above: 80}
  aim:
    description: player minus ball wanted (px); 9 on the right (angled left), -1 on the left
    perception: 0
    reference: {units: {side: 5.0}, value: 4.0}
  distance:
    description: player minus ball along x (px); kept at the aim
    perception: {signals: {player_x: 1.0, ball_x: -1.0}}
    reference: {unit: aim}
    gain: 0.5
    output: {function: proportional, limit: [-12.0, 12.0]}
  direction:
    description: the player's velocity along x (px per frame); gain 0 (the box's jumps are no velocity)
    perception: player_v
    reference: {unit: distance}
    gain: 0.0
    output: {function: proportional, limit: [-24.0, 24.0]}
  position:
    description: player minus ball along x (px)
    perception: {signals: {player_x: 1.0, ball_x: -1.0}}
    reference: {units: {direction: 1.0, aim: 1.0}}
    gain: 4.0
    output: {function: proportional, limit: [-2.0, 2.0]}
  press:
    description: signed press rate (-1 full LEFT .. +1 full RIGHT)
    perception: press_rate_horizontal
    reference: {unit: position}
    gain: 1.0
    output: {function: proportional}
actuator:
  axes:
    horizontal: {input: press, positive: RIGHT, negative: LEFT, dead_band: 0.5, press_rate_slow: 50}
    fire: {input: serve, positive: FIRE, dead_band: 0.5, press_limit: 2}
  launch: {enabled: false}
run:
  episodes: 1
  seed: 100
