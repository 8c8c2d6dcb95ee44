# Made by scripts/make_crowd_scenes.py: a seeded synthetic crowd, non-reactive discs
# on straight-line paths at 0.5-1.5 m/s crossing an open 10 x 10 m arena (counter flow,
# 25 pedestrians entering over 120 s; seed 1, case 9).
name: synthetic_09
description: "25 pedestrians, counter flow, straight-line paths"
world:
  moving:
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[16.605, 5.044, 10.5], [28.495, 3.947, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[35.305, 8.114, 10.5], [54.147, 7.297, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[108.888, 6.505, 10.5], [117.271, 4.79, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[30.545, 1.947, 10.5], [40.4, 2.723, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[3.576, 2.589, 10.5], [22.162, 7.311, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[69.929, 1.9, 10.5], [82.803, 6.92, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[39.44, 7.517, 10.5], [51.82, 1.844, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[117.668, 7.77, 10.5], [128.509, 3.182, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[21.018, 5.165, 10.5], [40.601, 4.419, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[70.929, 6.986, 10.5], [82.12, 3.514, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[35.117, 2.921, 10.5], [46.744, 2.285, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[79.904, 1.5, 10.5], [88.231, 3.198, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[88.473, 6.147, 10.5], [102.294, 1.069, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[54.553, 2.353, 10.5], [64.072, 8.587, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[40.632, 2.479, 10.5], [50.188, 1.656, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[20.665, 2.479, 10.5], [40.233, 1.358, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[12.959, 5.799, 10.5], [21.423, 3.066, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[8.284, 1.86, 10.5], [22.033, 3.034, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[71.449, 8.013, 10.5], [85.6, 4.728, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[75.799, 5.022, 10.5], [85.572, 7.299, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[115.835, 8.843, 10.5], [129.494, 3.705, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[4.123, 3.803, 10.5], [15.647, 4.811, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[72.744, 7.85, 10.5], [83.576, 1.182, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[46.111, 8.647, 10.5], [65.094, 3.24, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[10.899, 8.577, 10.5], [25.418, 1.152, -0.5]]}
task:
  start: {x: 5, y: 0.5, heading_deg: 90}
  goal: [5, 9.5]
planner:
  type: mcsb
sim:
  max_time: 150
  seed: 1
