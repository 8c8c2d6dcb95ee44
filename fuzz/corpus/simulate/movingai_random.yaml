# The MovingAI room-32-32-4 map (Sturtevant 2012; see maps/README.md) at 0.2 m per cell:
# 6.4 x 6.4 m of 0.6 m rooms joined by 0.2 m doors (> 2r ~= 0.086 m).
# Cell (col, row) has its centre at x = (col + 0.5) * 0.2, y = (31 - row + 0.5) * 0.2
# (row 0 is the top row). Start: cell (3, 30) in the bottom-left room strip, facing east;
# the chain lies straight behind it in cells (1..3, 30), all free. Goal: cell (30, 1) in
# the top-right room.
name: movingai_random
description: "MovingAI room-32-32-4 at 0.2 m/cell, bottom-left room to top-right room"
world:
  maps:
    - {type: movingai, file: maps/room-32-32-4.map, cell_size: 0.2, origin: [0, 0]}
task:
  start: {x: 0.7, y: 0.3, heading_deg: 0}
  goal: [6.1, 6.1]
planner:
  type: mcsb
sim:
  max_time: 600
  seed: 1
