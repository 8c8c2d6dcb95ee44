# The Figure 10 local minimum with the robot already inside the U: ahead and to both sides
# there are only walls, so the head must pan, find nothing open toward the goal, and the
# chain must back out along its own path before it can go round an arm. (In u_trap.yaml
# the robot sees the arm ends from outside and may avoid the U without entering it.)
name: u_trap_inside
description: "Inside the U of u_trap.yaml: escape by panning and backing out"
world:
  obstacles:
    - {type: rectangle, center: [2.5, 3.0], size: [1.7, 0.1], heading_deg: 0}
    - {type: rectangle, center: [1.7, 2.4], size: [0.1, 1.2], heading_deg: 0}
    - {type: rectangle, center: [3.3, 2.4], size: [0.1, 1.2], heading_deg: 0}
task:
  start: {x: 2.5, y: 2.5, heading_deg: 90}
  goal: [2.5, 4.5]
planner:
  type: mcsb
sim:
  max_time: 600
  seed: 1
