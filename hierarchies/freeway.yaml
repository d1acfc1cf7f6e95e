# Freeway from YAML only, on the generic `objects` perception (grayscale frames).
# Each lane's car (lanes 0-4 drive left, 5-9 right, 0.19 to 1 px a frame) is seen only in danger
# windows: the columns where it is now if it will overlap the chicken (columns 44-49) while the
# chicken crosses that lane (`car`), waits below it (`stay`) or stands at its edge (`edge`). Above
# the tree: the row the chicken's top should reach, beyond the far pavement or its wait row.
name: freeway
description: The chicken crosses lane by lane; it waits at the top of its lane while a car will cross its path in the lane ahead.
env:
  id: ALE/Freeway-v5
  frameskips: [1, 4]
  kwargs: {frameskip: 1, repeat_action_probability: 0.0, obs_type: grayscale}
perception:
  plugin: objects
  params:
    player: chicken
    axis: y
    velocity_unit: frame
    velocity_steps: 4
    objects:
      chicken: {colours: [233], rows: [15, 197], columns: [48, 52], extent: true}
      car0: {colours: [68], rows: [27, 37], columns: [44, 54]}
      stay0: {colours: [68], rows: [27, 37], columns: [44, 52]}
      edge0: {colours: [68], rows: [27, 37], columns: [47, 52]}
      car1: {colours: [203], rows: [43, 53], columns: [45, 55]}
      stay1: {colours: [203], rows: [43, 53], columns: [44, 53]}
      edge1: {colours: [203], rows: [43, 53], columns: [47, 53]}
      car2: {colours: [95], rows: [59, 69], columns: [45, 56]}
      stay2: {colours: [95], rows: [59, 69], columns: [44, 53]}
      edge2: {colours: [95], rows: [59, 69], columns: [47, 53]}
      car3: {colours: [146], rows: [75, 85], columns: [47, 60]}
      stay3: {colours: [146], rows: [75, 85], columns: [44, 55]}
      edge3: {colours: [146], rows: [75, 85], columns: [47, 55]}
      car4: {colours: [41], rows: [91, 101], columns: [51, 69]}
      stay4: {colours: [41], rows: [91, 101], columns: [44, 59]}
      edge4: {colours: [41], rows: [91, 101], columns: [47, 59]}
      car5: {colours: [110], rows: [107, 117], columns: [27, 45]}
      stay5: {colours: [110], rows: [107, 117], columns: [35, 50]}
      edge5: {colours: [110], rows: [107, 117], columns: [38, 50]}
      car6: {colours: [104], rows: [123, 133], columns: [35, 48]}
      stay6: {colours: [104], rows: [123, 133], columns: [39, 50]}
      edge6: {colours: [104], rows: [123, 133], columns: [42, 50]}
      car7: {colours: [90], rows: [139, 149], columns: [38, 50]}
      stay7: {colours: [90], rows: [139, 149], columns: [41, 50]}
      edge7: {colours: [90], rows: [139, 149], columns: [44, 50]}
      car8: {colours: [157], rows: [155, 165], columns: [39, 50]}
      stay8: {colours: [157], rows: [155, 165], columns: [41, 50]}
      edge8: {colours: [157], rows: [155, 165], columns: [44, 50]}
      car9: {colours: [193], rows: [171, 181], columns: [40, 50]}
      stay9: {colours: [193], rows: [171, 181], columns: [42, 50]}
      edge9: {colours: [193], rows: [171, 181], columns: [45, 50]}
units:
  lane:
    description: the lane the chicken's top is in (0 the top lane .. 9, 10 the near pavement)
    perception: {signals: {chicken_top: 1.0}, bias: -26.5}
    reference: 0
    gain: -0.0625
  blocked:
    description: 1 while a car is in the danger window of the lane ahead, else 0
    switch: {function: selector, by: {unit: lane}, inputs: [0, {signal: car0_present}, {signal: car1_present}, {signal: car2_present}, {signal: car3_present}, {signal: car4_present}, {signal: car5_present}, {signal: car6_present}, {signal: car7_present}, {signal: car8_present}, {signal: car9_present}]}
  stop:
    description: the row the chicken's top waits at, near the top of its own lane (the tree stops 1 px short)
    switch: {function: selector, by: {unit: lane}, inputs: [22, 38, 54, 70, 86, 102, 118, 134, 150, 166, 182]}
  dodge:
    description: +1 to step up out of the way of its own lane's car, -1 to step back from the lane ahead's
    switch: {function: selector, by: {unit: lane}, inputs: [0, {signals: {stay1_present: 1.0, edge0_present: -1.0}}, {signals: {stay2_present: 1.0, edge1_present: -1.0}}, {signals: {stay3_present: 1.0, edge2_present: -1.0}}, {signals: {stay4_present: 1.0, edge3_present: -1.0}}, {signals: {stay5_present: 1.0, edge4_present: -1.0}}, {signals: {stay6_present: 1.0, edge5_present: -1.0}}, {signals: {stay7_present: 1.0, edge6_present: -1.0}}, {signals: {stay8_present: 1.0, edge7_present: -1.0}}, {signals: {stay9_present: 1.0, edge8_present: -1.0}}, 0]}
  wait:
    description: the row the chicken waits at, 4 px above or below its stop when dodging
    perception: 0
    reference: {units: {stop: 1.0, dodge: -4.0}}
  row:
    description: the row the chicken's top should reach; beyond the far pavement, or its wait row while blocked
    switch: {function: selector, by: {unit: blocked}, inputs: [-10, {unit: wait}]}
  distance:
    description: the chicken's top row (px); kept at the row above
    perception: chicken_top
    reference: {unit: row}
    gain: 0.5
    output: {function: proportional, limit: [-12.0, 12.0]}
  direction:
    description: the chicken's vertical velocity (px per frame, + down)
    perception: player_v
    reference: {unit: distance}
    gain: 2.0
    output: {function: proportional, limit: [-24.0, 24.0]}
  position:
    description: the chicken's top row (px)
    perception: chicken_top
    reference: {units: {direction: 1.0, row: 1.0}}
    gain: 0.25
    output: {function: proportional, limit: [-2.0, 2.0]}
  press:
    description: signed button-press rate (-1 full UP .. +1 full DOWN)
    perception: press_rate
    reference: {unit: position}
    gain: 1.0
    output: {function: proportional}
actuator:
  input: press
  positive: DOWN
  negative: UP
  dead_band: 0.5
  press_rate_slow: 1
run:
  episodes: 1
  seed: 100
