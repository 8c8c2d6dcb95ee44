# One 3 m wall across the straight line: the robot has to leave the line at an open point
# (one of the wall's ends) and come back to it behind the wall.
name: long_wall
description: "A 3.0 x 0.1 m wall between start and goal"
world:
  obstacles:
    - {type: rectangle, center: [2.5, 2.5], size: [3.0, 0.1], heading_deg: 0}
task:
  start: {x: 2.5, y: 0.5, heading_deg: 90}
  goal: [2.5, 4.5]
planner:
  type: mcsb
sim:
  max_time: 600
  seed: 1
