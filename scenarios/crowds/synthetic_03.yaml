# Made by scripts/make_crowd_scenes.py: a seeded synthetic crowd, non-reactive discs
# on straight-line paths at 0.5-1.5 m/s crossing an open 10 x 10 m arena (cross flow,
# 25 pedestrians entering over 120 s; seed 1, case 3).
name: synthetic_03
description: "25 pedestrians, cross flow, straight-line paths"
world:
  moving:
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[100.419, -0.5, 2.093], [108.416, 10.5, 4.648]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[26.462, 10.5, 5.021], [36.494, -0.5, 5.773]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[67.711, -0.5, 6.824], [79.407, 10.5, 4.152]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[98.986, -0.5, 3.215], [111.663, 10.5, 3.014]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[65.096, -0.5, 3.232], [75.891, 10.5, 4.977]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[115.878, 10.5, 6.934], [123.984, -0.5, 4.323]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[98.141, 10.5, 2.846], [106.572, -0.5, 7.795]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[13.168, 10.5, 4.319], [27.81, -0.5, 6.33]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[8.008, -0.5, 1.356], [16.321, 10.5, 6.149]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[103.54, 10.5, 5.728], [116.003, -0.5, 1.421]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[16.247, 10.5, 6.122], [24.334, -0.5, 8.449]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[18.942, 10.5, 7.217], [28.354, -0.5, 1.433]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[104.989, 10.5, 3.733], [125.224, -0.5, 3.49]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[116.037, -0.5, 8.052], [129.815, 10.5, 8.142]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[102.069, 10.5, 6.692], [124.792, -0.5, 2.03]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[96.989, -0.5, 5.744], [107.97, 10.5, 7.037]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[87.72, -0.5, 5.561], [100.904, 10.5, 2.323]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[2.226, 10.5, 5.129], [10.362, -0.5, 3.122]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[25.142, 10.5, 1.227], [37.67, -0.5, 8.842]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[71.959, 10.5, 1.262], [82.12, -0.5, 3.024]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[83.328, 10.5, 6.025], [103.601, -0.5, 6.774]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[43.017, -0.5, 1.244], [52.655, 10.5, 7.06]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[110.61, -0.5, 2.282], [121.475, 10.5, 7.349]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[87.052, -0.5, 6.572], [105.701, 10.5, 7.09]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[103.578, -0.5, 2.962], [113.049, 10.5, 2.714]]}
task:
  start: {x: 5, y: 0.5, heading_deg: 90}
  goal: [5, 9.5]
planner:
  type: mcsb
sim:
  max_time: 150
  seed: 1
