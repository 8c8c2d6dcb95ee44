# The goal sits inside a closed square ring (1.0 m side, 0.1 m walls). There is no way in:
# the planner must try every sub-goal round the ring and then report "unreachable".
name: enclosed_goal
description: "Goal inside a closed 1 m square ring: must end unreachable"
world:
  obstacles:
    - {type: rectangle, center: [2.5, 2.0], size: [1.1, 0.1]}
    - {type: rectangle, center: [2.5, 3.0], size: [1.1, 0.1]}
    - {type: rectangle, center: [2.0, 2.5], size: [0.1, 1.1]}
    - {type: rectangle, center: [3.0, 2.5], size: [0.1, 1.1]}
task:
  start: {x: 2.5, y: 0.5, heading_deg: 90}
  goal: [2.5, 2.5]
planner:
  type: mcsb
sim:
  max_time: 900
  seed: 1
