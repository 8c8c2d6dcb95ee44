# A wall across y = 2.5 from x = 0.5 to 4.5 with a 0.06 m slot at x = 2.5. The slot is
# narrower than the virtual circle's diameter 2r ~= 0.086 m, so SAFE_POINT must reject it
# and the robot has to go round one of the wall's ends.
name: narrow_gap
description: "Wall with a 0.06 m slot (< 2r): must go round a wall end"
world:
  obstacles:
    - {type: rectangle, center: [1.485, 2.5], size: [1.97, 0.1], heading_deg: 0}  # x 0.5 .. 2.47
    - {type: rectangle, center: [3.515, 2.5], size: [1.97, 0.1], heading_deg: 0}  # x 2.53 .. 4.5
task:
  start: {x: 2.5, y: 0.5, heading_deg: 90}
  goal: [2.5, 4.5]
planner:
  type: mcsb
sim:
  max_time: 600
  seed: 1
