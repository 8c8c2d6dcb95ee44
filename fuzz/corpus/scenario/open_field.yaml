# No obstacles at all: the planner must drive (almost) straight to the goal.
name: open_field
description: "Empty plane: a diagonal run from (0.5, 0.5) to (4.5, 4.5)"
task:
  start: {x: 0.5, y: 0.5, heading_deg: 45}
  goal: [4.5, 4.5]
planner:
  type: mcsb
sim:
  max_time: 600
  seed: 1
