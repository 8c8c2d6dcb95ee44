# Exact swept tests (issue 10): real contacts by 1 mm must still be caught. A 0.5 x 0.3 m
# box bounces along y = 0.179 (its lower side at 0.029, 1 mm into the chain's top side at
# 0.03) over x = 0.5 .. 0.9; a disc of radius 0.1 m zigzags past (as in graze_track.yaml)
# with its lowest samples at y = 0.129 (1 mm into the chain) around t = 9 s. The run goes on
# after a collision, so both are recorded.
name: cross_1mm
description: "a box and a track each 1 mm into a passing chain"
world:
  moving:
    - shape: {type: rectangle, size: [0.5, 0.3]}
      motion: {type: bounce, a: [0.5, 0.179], b: [0.9, 0.179], speed: 0.3}
    - shape: {type: circle, radius: 0.1}
      motion:
        type: track
        samples: [[6.6, 2.2375, 0.129000], [7.0, 2.1375, 0.179000], [7.4, 2.0375, 0.129000], [7.8, 1.9375, 0.179000], [8.2, 1.8375, 0.129000], [8.6, 1.7375, 0.179000], [9.0, 1.6375, 0.129000], [9.4, 1.5375, 0.179000], [9.8, 1.4375, 0.129000], [10.2, 1.3375, 0.179000], [10.6, 1.2375, 0.129000], [11.0, 1.1375, 0.179000], [11.4, 1.0375, 0.129000]]
task:
  start: {x: 0.0, y: 0.0, heading_deg: 0}
  goal: [4.5, 0.0]
planner:
  type: mcsb
sim:
  max_time: 30
  stop_on_collision: false
