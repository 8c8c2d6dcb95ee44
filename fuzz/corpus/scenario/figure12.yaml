# Reconstruction of the paper's Figure 12: start at the bottom (2.5, 0.4), goal at the top
# (2.5, 5.6), six green static rectangles (the straight line is blocked at y = 1.5, 3.6 and
# 5.0) and one grey moving rectangle (0.5 x 0.3 m) that crosses the route mid-run.
# Timing: the grey box bounces along y = 2.65 between x = 0.6 and 5.3 at 0.2 m/s. MCSB with
# its moving-obstacle logic off (planner.params.dynamic: 0) goes round the first rectangle
# and crosses y = 2.65 at t = 14.3 s near x = 3.43: the box starts at x = 0.6 so that it is
# there then (0.6 + 14.3 * 0.2 = 3.46). With the logic on, the box is recognised as moving
# and avoided; with it off, the planner takes the box for a wall, and its trail blocks the
# way (measured: dynamic on reaches the goal in 37 s; off ends in a collision at t = 94 s).
# The band y = 2.5 .. 2.8 it sweeps is clear of the static rectangles.
name: figure12
description: "Paper Figure 12: green static rectangles and one grey moving rectangle crossing mid-run"
world:
  obstacles:
    - {type: rectangle, center: [2.4, 1.5], size: [1.2, 0.2]}
    - {type: rectangle, center: [3.9, 1.9], size: [0.6, 0.3]}
    - {type: rectangle, center: [2.7, 3.6], size: [1.0, 0.2]}
    - {type: rectangle, center: [1.2, 4.3], size: [0.5, 0.5], heading_deg: 45}
    - {type: rectangle, center: [3.7, 4.5], size: [0.9, 0.2], heading_deg: -20}
    - {type: rectangle, center: [2.3, 5.0], size: [0.6, 0.15]}
  moving:
    - shape: {type: rectangle, size: [0.5, 0.3]}
      motion: {type: bounce, a: [0.6, 2.65], b: [5.3, 2.65], speed: 0.2}
task:
  start: {x: 2.5, y: 0.4, heading_deg: 90}
  goal: [2.5, 5.6]
planner:
  type: mcsb
sim:
  max_time: 100
  seed: 1
