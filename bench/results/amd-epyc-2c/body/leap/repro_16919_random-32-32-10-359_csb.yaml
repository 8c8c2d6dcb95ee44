# centibug bench: random-32-32-10-359 x csb x seed 1
name: random-32-32-10-359
description: MovingAI random-32-32-10-random-1.scen row 359 (bucket 5, octile 22 cells) at 0.2 m per cell
world:
  maps:
    - {type: movingai, file: data:movingai/maps/random-32-32-10.map, cell_size: 0.2}
task:
  start: {x: 4.5, y: 1.5, heading_deg: 108}
  goal: [0.30000000000000004, 1.3]
planner:
  type: csb
sim:
  max_time: 211.66000001327433
  seed: 1
  scan_record_every: 0
