# An 11 m wall across y = 2.5 (x = -3 .. 8) with a 0.25 m gap at x = 2.5. The gap is wider
# than 2r ~= 0.086 m, and going round the ends is far, so the robot must pass the gap.
name: wide_gap
description: "Long wall with a 0.25 m gap (> 2r): must pass through the gap"
world:
  obstacles:
    - {type: rectangle, center: [-0.3125, 2.5], size: [5.375, 0.1], heading_deg: 0}  # x -3 .. 2.375
    - {type: rectangle, center: [5.3125, 2.5], size: [5.375, 0.1], heading_deg: 0}   # x 2.625 .. 8
task:
  start: {x: 2.5, y: 0.5, heading_deg: 90}
  goal: [2.5, 4.5]
planner:
  type: mcsb
sim:
  max_time: 600
  seed: 1
