# A slower 0.3 x 0.3 m box ahead on the robot's line, going the same way at 0.08 m/s: the
# robot must overtake it (or fall in behind it), never run into its back.
# Timing: box centre at y = 1.5 + 0.08 t, its rear at y = 1.35 + 0.08 t; the head's front
# (centre + r, r ~ 0.043) at y = 0.543 + 0.2 t. Closing speed 0.12 m/s over 0.807 m: a
# straight-driving robot would hit it at t = 6.7 s (y ~ 1.89). The box passes the goal
# (2.5, 4.5) at t = 37.5 s and goes on.
name: moving_overtake
description: "A slower box ahead going the same way (0.08 m/s): overtake without touching"
world:
  moving:
    - shape: {type: rectangle, size: [0.3, 0.3]}
      motion: {type: constant, start: [2.5, 1.5], velocity: [0.0, 0.08]}
task:
  start: {x: 2.5, y: 0.5, heading_deg: 90}
  goal: [2.5, 4.5]
planner:
  type: mcsb
sim:
  max_time: 100
  seed: 1
