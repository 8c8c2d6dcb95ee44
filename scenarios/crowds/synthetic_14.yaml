# Made by scripts/make_crowd_scenes.py: a seeded synthetic crowd, non-reactive discs
# on straight-line paths at 0.5-1.5 m/s crossing an open 10 x 10 m arena (mixed flow,
# 25 pedestrians entering over 120 s; seed 1, case 14).
name: synthetic_14
description: "25 pedestrians, mixed flow, straight-line paths"
world:
  moving:
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[76.296, 7.144, 10.5], [84.824, 5.044, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[103.964, 10.5, 6.767], [123.079, -0.5, 3.137]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[73.871, 8.843, -0.5], [88.056, 1.908, 10.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[109.089, 1.668, -0.5], [121.763, 7.813, 10.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[41.152, 6.074, -0.5], [53.649, 6.415, 10.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[13.4, 4.976, 10.5], [26.286, 6.724, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[61.576, 4.102, 10.5], [75.938, 8.774, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[100.386, 10.5, 7.08], [113.582, -0.5, 3.693]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[89.227, -0.5, 2.595], [102.103, 10.5, 2.751]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[45.581, 7.642, 10.5], [64.422, 7.101, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[114.39, 3.102, -0.5], [123.088, 4.393, 10.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[24.022, 1.691, -0.5], [32.162, 6.223, 10.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[17.375, -0.5, 2.897], [28.234, 10.5, 7.144]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[82.473, -0.5, 3.677], [91.503, 10.5, 5.454]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[24.691, 2.238, 10.5], [36.257, 2.373, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[73.574, 10.5, 4.679], [89.727, -0.5, 5.299]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[1.953, -0.5, 6.49], [9.752, 10.5, 7.656]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[20.355, 6.82, -0.5], [30.93, 5.413, 10.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[90.499, 10.5, 5.985], [109.774, -0.5, 8.098]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[78.01, 10.5, 3.034], [98.403, -0.5, 6.913]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[110.781, 10.5, 5.286], [125.231, -0.5, 6.899]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[29.302, 7.163, 10.5], [46.394, 6.985, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[94.392, 10.5, 2.84], [103.294, -0.5, 7.983]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[46.189, 2.402, -0.5], [54.245, 3.145, 10.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[19.457, 8.447, 10.5], [40.125, 3.752, -0.5]]}
task:
  start: {x: 5, y: 0.5, heading_deg: 90}
  goal: [5, 9.5]
planner:
  type: mcsb
sim:
  max_time: 150
  seed: 1
