# full.yaml at 2716db3, run 16848: MCSB curled its chain in creep-and-turn and drove its head into rake 3 (0.19 mm, t = 21.05 s): the body guard predicted the followers along their headings (tests/body_guard_test.cc).
name: random-32-32-10-327
description: MovingAI random-32-32-10-random-1.scen row 327 (bucket 7, octile 31.48528137 cells) at 0.2 m per cell
world:
  maps:
    - {type: movingai, file: data:movingai/maps/random-32-32-10.map, cell_size: 0.2}
task:
  start: {x: 5.9, y: 0.5, heading_deg: 168}
  goal: [0.1, 1.7000000000000002]
planner:
  type: mcsb
sim:
  max_time: 294.7292856567779
  seed: 1
  scan_record_every: 0
