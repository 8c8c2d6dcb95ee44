# Four obstacles crossing the straight route (2.5, 0.5) -> (2.5, 4.5) at different times,
# from both sides. The head (0.2 m/s) is on y = Y at t = (Y - 0.5) / 0.2; each obstacle is
# timed to be at x = 2.5 on its line y = Y within ~0.5 s of the head:
#   A: y = 1.5 (head at t = 5),    from the left,  0.20 m/s, at x = 2.5 at t = 5.5:  start x = 1.4
#   B: y = 2.5 (head at t = 10),   from the right, 0.25 m/s, at x = 2.5 at t = 10:   start x = 5.0
#   C: y = 3.5 (head at t = 15),   from the left,  0.30 m/s, at x = 2.5 at t = 15.5: start x = -2.15
#   D: y = 4.0 (head at t = 17.5), from the right, 0.20 m/s, at x = 2.5 at t = 17.5: start x = 6.0
name: moving_several
description: "Four obstacles cross the route at different times, from both sides"
world:
  moving:
    - shape: {type: rectangle, size: [0.25, 0.25]}
      motion: {type: constant, start: [1.4, 1.5], velocity: [0.2, 0.0]}
    - shape: {type: rectangle, size: [0.3, 0.2]}
      motion: {type: constant, start: [5.0, 2.5], velocity: [-0.25, 0.0]}
    - shape: {type: circle, radius: 0.15}
      motion: {type: constant, start: [-2.15, 3.5], velocity: [0.3, 0.0]}
    - shape: {type: rectangle, size: [0.25, 0.25]}
      motion: {type: constant, start: [6.0, 4.0], velocity: [-0.2, 0.0]}
task:
  start: {x: 2.5, y: 0.5, heading_deg: 90}
  goal: [2.5, 4.5]
planner:
  type: mcsb
sim:
  max_time: 100
  seed: 1
