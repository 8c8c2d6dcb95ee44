# A 5 x 5 m arena closed by boundary walls, with two long walls that make three corridors
# (joined at alternate ends) and three short walls that each leave a >= 0.55 m passage.
# Start bottom-left, goal top-right; the way through is a zig-zag:
#   bottom corridor east -> up at the right end -> middle corridor west -> up at the left
#   end -> top corridor east to the goal.
name: small_maze
description: "5 x 5 m walled arena with a zig-zag maze (corridors >= 0.55 m)"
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
task:
  start: {x: 0.5, y: 0.6, heading_deg: 90}
  goal: [4.5, 4.4]
planner:
  type: mcsb
sim:
  max_time: 600
  seed: 1
