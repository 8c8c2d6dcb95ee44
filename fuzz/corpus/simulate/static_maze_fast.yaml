# The small_maze walls (see small_maze.yaml) with the robot at 1.0 m/s instead of 0.2.
# Every obstacle is static: at five times the speed, the apparent motion of wall points
# between scans (new points along long walls, range-limit ends sliding) is much larger, and
# none of it may be classed as a moving obstacle. The zig-zag is ~15 m, ~15 s at 1 m/s.
name: static_maze_fast
description: "The small_maze walls with the robot at 1.0 m/s: nothing may be classed as moving"
world:
  obstacles:
    # boundary (centred on x = 0, x = 5, y = 0, y = 5; 0.1 m thick)
    - {type: rectangle, center: [2.5, 0.0], size: [5.1, 0.1]}
    - {type: rectangle, center: [2.5, 5.0], size: [5.1, 0.1]}
    - {type: rectangle, center: [0.0, 2.5], size: [0.1, 5.1]}
    - {type: rectangle, center: [5.0, 2.5], size: [0.1, 5.1]}
    # long walls: y = 1.7 from x = 0.05 to 3.9 (open at the right), y = 3.35 from x = 1.1
    # to 4.95 (open at the left); each opening is 1.05 m wide
    - {type: rectangle, center: [1.975, 1.7], size: [3.85, 0.1]}
    - {type: rectangle, center: [3.025, 3.35], size: [3.85, 0.1]}
    # short walls: bottom corridor x = 2.0, y 0.6 .. 1.65 (passage 0.55 m below it);
    # middle corridor x = 2.2, y 1.75 .. 2.7 (0.6 m above); top corridor x = 3.0,
    # y 3.4 .. 4.3 (0.65 m above)
    - {type: rectangle, center: [2.0, 1.125], size: [0.1, 1.05]}
    - {type: rectangle, center: [2.2, 2.225], size: [0.1, 0.95]}
    - {type: rectangle, center: [3.0, 3.85], size: [0.1, 0.9]}
robot:
  speed: 1.0
task:
  start: {x: 0.5, y: 0.6, heading_deg: 90}
  goal: [4.5, 4.4]
planner:
  type: mcsb
sim:
  max_time: 100
  seed: 1
