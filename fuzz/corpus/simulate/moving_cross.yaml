# One 0.3 x 0.3 m box crossing the robot's straight route from the left at 0.25 m/s, timed
# to collide with the head if the robot ignored it.
# Timing: the robot drives (2.5, 0.5) -> (2.5, 4.5) at 0.2 m/s, so its head reaches
# y = 2.5 at t = 2.0 / 0.2 = 10 s. The box moves along y = 2.5 and must be at x = 2.5 at
# t = 10 s: start x = 2.5 - 0.25 * 10 = 0.0. (At t = 0 it is 3.2 m from the head, just
# outside the 3 m sensor range.)
name: moving_cross
description: "A box crosses the straight route from the side, on a collision course with the head"
world:
  moving:
    - shape: {type: rectangle, size: [0.3, 0.3]}
      motion: {type: constant, start: [0.0, 2.5], velocity: [0.25, 0.0], start_time: 0}
task:
  start: {x: 2.5, y: 0.5, heading_deg: 90}
  goal: [2.5, 4.5]
planner:
  type: mcsb
sim:
  max_time: 100
  seed: 1
