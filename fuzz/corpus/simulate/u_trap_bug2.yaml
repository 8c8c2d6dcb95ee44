# The paper's Figure 10 local minimum: a U whose opening faces the robot. Driving toward the
# goal leads into the U, where no open point is visible ahead; the head must pan and the
# chain back out along its own path before it can go round an arm.
name: u_trap
description: "U-shaped trap opening toward the robot (Figure 10 local minimum)"
world:
  obstacles:
    # bottom of the U (the far side from the robot): x = 1.65 .. 3.35 at y = 3.0
    - {type: rectangle, center: [2.5, 3.0], size: [1.7, 0.1], heading_deg: 0}
    # arms at x = 1.7 and x = 3.3, from y = 1.8 to 3.0
    - {type: rectangle, center: [1.7, 2.4], size: [0.1, 1.2], heading_deg: 0}
    - {type: rectangle, center: [3.3, 2.4], size: [0.1, 1.2], heading_deg: 0}
task:
  start: {x: 2.5, y: 1.0, heading_deg: 90}
  goal: [2.5, 4.5]
planner:
  type: bug2
sim:
  max_time: 600
  seed: 1
