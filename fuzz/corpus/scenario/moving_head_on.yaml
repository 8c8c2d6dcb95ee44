# A 0.3 x 0.3 m box coming straight at the robot along its own line x = 2.5.
# Timing: the head starts at y = 0.5 going up at 0.2 m/s; the box starts at y = 5.5 going
# down at 0.15 m/s. Closing speed 0.35 m/s over 5 m: centres would meet at t = 14.3 s near
# y = 3.36 (the box front touches the head front ~0.5 s earlier). The box enters the 3 m
# sensor range at t = (5.0 - 3.0) / 0.35 = 5.7 s. It passes over the goal (2.5, 4.5) at
# t = 6.7 s and then keeps going down the line.
name: moving_head_on
description: "A box drives head-on down the robot's straight line"
world:
  moving:
    - shape: {type: rectangle, size: [0.3, 0.3]}
      motion: {type: constant, start: [2.5, 5.5], velocity: [0.0, -0.15]}
task:
  start: {x: 2.5, y: 0.5, heading_deg: 90}
  goal: [2.5, 4.5]
planner:
  type: mcsb
sim:
  max_time: 100
  seed: 1
