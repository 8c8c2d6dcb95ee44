# Exact swept tests (issue 10): a 0.5 x 0.3 m box (figure12's) bounces along y = 0.22
# between x = 0.3 and 1.5 at 0.2 m/s, 0.04 m above the bodies' top side (y = 0.03) of a
# chain driving along y = 0 under it: 0.22 - 0.15 - 0.03 = 0.04. It turns round at t = 6 s
# and 12 s while the chain is under it. The old test reported false collisions here.
name: box_above_chain
description: "a box bouncing 0.04 m above a passing chain"
world:
  moving:
    - shape: {type: rectangle, size: [0.5, 0.3]}
      motion: {type: bounce, a: [0.3, 0.22], b: [1.5, 0.22], speed: 0.2}
task:
  start: {x: 0.0, y: 0.0, heading_deg: 0}
  goal: [2.5, 0.0]
planner:
  type: mcsb
sim:
  max_time: 30
