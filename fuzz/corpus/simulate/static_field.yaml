# A static field in the style of the paper's Figure 12 (no moving obstacle). A 5 x 6 m field, the
# centipede starts at the bottom facing up, the goal is at the top, and green static
# rectangles of assorted sizes stand in between. The straight line start -> goal is
# blocked three times; every gap between obstacles is at least 0.4 m (the robot's
# virtual circle has r ~= 0.043 m, its chain is ~0.33 m long).
name: static_field
description: "Figure-12-like field: static rectangles between a start at the bottom and a goal at the top"
world:
  obstacles:
    - {type: rectangle, center: [2.4, 1.5], size: [1.2, 0.2], heading_deg: 0}
    - {type: rectangle, center: [3.8, 2.2], size: [0.6, 0.3], heading_deg: 0}
    - {type: rectangle, center: [1.2, 2.5], size: [0.8, 0.25], heading_deg: 30}
    - {type: rectangle, center: [2.7, 3.2], size: [1.0, 0.2], heading_deg: 0}
    - {type: rectangle, center: [1.3, 4.0], size: [0.5, 0.5], heading_deg: 45}
    - {type: rectangle, center: [3.7, 4.1], size: [0.9, 0.2], heading_deg: -20}
    - {type: rectangle, center: [2.3, 4.8], size: [0.6, 0.15], heading_deg: 0}
task:
  start: {x: 2.5, y: 0.4, heading_deg: 90}
  goal: [2.5, 5.6]
  goal_tolerance: 0.05
planner:
  type: mcsb
sim:
  dt: 0.05
  max_time: 600
  seed: 1
