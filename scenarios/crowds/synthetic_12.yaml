# Made by scripts/make_crowd_scenes.py: a seeded synthetic crowd, non-reactive discs
# on straight-line paths at 0.5-1.5 m/s crossing an open 10 x 10 m arena (mixed flow,
# 10 pedestrians entering over 120 s; seed 1, case 12).
name: synthetic_12
description: "10 pedestrians, mixed flow, straight-line paths"
world:
  moving:
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[72.24, 4.907, 10.5], [88.446, 1.29, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[3.622, 10.5, 5.716], [11.504, -0.5, 4.774]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[90.392, -0.5, 1.392], [98.333, 10.5, 1.363]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[94.929, 2.995, -0.5], [113.574, 8.403, 10.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[64.594, 10.5, 5.889], [72.549, -0.5, 4.574]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[1.618, 4.167, 10.5], [22.185, 6.764, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[102.417, 7.921, -0.5], [112.546, 3.963, 10.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[71.751, 4.932, 10.5], [82.151, 5.679, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[13.045, 10.5, 6.977], [21.345, -0.5, 2.489]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[65.321, -0.5, 4.752], [84.517, 10.5, 5.697]]}
task:
  start: {x: 5, y: 0.5, heading_deg: 90}
  goal: [5, 9.5]
planner:
  type: mcsb
sim:
  max_time: 150
  seed: 1
