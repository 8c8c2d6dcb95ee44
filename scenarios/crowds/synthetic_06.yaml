# Made by scripts/make_crowd_scenes.py: a seeded synthetic crowd, non-reactive discs
# on straight-line paths at 0.5-1.5 m/s crossing an open 10 x 10 m arena (counter flow,
# 10 pedestrians entering over 120 s; seed 1, case 6).
name: synthetic_06
description: "10 pedestrians, counter flow, straight-line paths"
world:
  moving:
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[117.619, 8.317, 10.5], [125.552, 7.454, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[62.006, 3.027, 10.5], [80.275, 2.989, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[17.932, 6.502, 10.5], [40.439, 1.973, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[38.674, 4.168, 10.5], [46.897, 5.19, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[79.701, 6.632, 10.5], [92.227, 4.755, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[27.305, 4.162, 10.5], [43.548, 2.937, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[68.869, 3.209, 10.5], [78.272, 1.74, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[32.59, 7.553, 10.5], [40.686, 6.304, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[57.143, 3.249, 10.5], [67.546, 5.096, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[109.246, 2.201, 10.5], [118.722, 1.603, -0.5]]}
task:
  start: {x: 5, y: 0.5, heading_deg: 90}
  goal: [5, 9.5]
planner:
  type: mcsb
sim:
  max_time: 150
  seed: 1
