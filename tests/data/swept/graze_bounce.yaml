# Exact swept tests (issue 10): five 0.5 x 0.3 m boxes bounce along x, each over a 0.4 m
# stretch, beside the straight route of the default chain (rakes 0.05 x 0.06 m: the bodies'
# sides at y = +-0.03) at gaps of 1, 5, 10, 20 and 40 mm, alternately above and below. Each
# turns round (heading + pi) every 1.33 s, several times while the chain passes under it:
# where the old relative-frame test crossed the box. Driven straight (+x) by the test, the
# true gap to each box is exactly its design gap; no contact is real.
name: graze_bounce
description: "boxes bouncing beside a passing chain at 1-40 mm"
world:
  moving:
    # gap 1 mm above: |y| = 0.03 + 0.001 + 0.15
    - shape: {type: rectangle, size: [0.5, 0.3]}
      motion: {type: bounce, a: [0.5, 0.181], b: [0.9, 0.181], speed: 0.3}
    # gap 5 mm below: |y| = 0.03 + 0.005 + 0.15
    - shape: {type: rectangle, size: [0.5, 0.3]}
      motion: {type: bounce, a: [1.2, -0.185], b: [1.6, -0.185], speed: 0.3}
    # gap 10 mm above: |y| = 0.03 + 0.01 + 0.15
    - shape: {type: rectangle, size: [0.5, 0.3]}
      motion: {type: bounce, a: [1.9, 0.190], b: [2.3, 0.190], speed: 0.3}
    # gap 20 mm below: |y| = 0.03 + 0.02 + 0.15
    - shape: {type: rectangle, size: [0.5, 0.3]}
      motion: {type: bounce, a: [2.6, -0.200], b: [3.0, -0.200], speed: 0.3}
    # gap 40 mm above: |y| = 0.03 + 0.04 + 0.15
    - shape: {type: rectangle, size: [0.5, 0.3]}
      motion: {type: bounce, a: [3.3, 0.220], b: [3.7, 0.220], speed: 0.3}
task:
  start: {x: 0.0, y: 0.0, heading_deg: 0}
  goal: [4.5, 0.0]
planner:
  type: mcsb
sim:
  max_time: 30
