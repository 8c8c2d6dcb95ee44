# Made by scripts/make_crowd_scenes.py: a seeded synthetic crowd, non-reactive discs
# on straight-line paths at 0.5-1.5 m/s crossing an open 10 x 10 m arena (cross flow,
# 25 pedestrians entering over 120 s; seed 1, case 2).
name: synthetic_02
description: "25 pedestrians, cross flow, straight-line paths"
world:
  moving:
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[98.63, 10.5, 4.447], [112.787, -0.5, 4.36]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[24.719, -0.5, 1.744], [35.616, 10.5, 7.999]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[22.185, -0.5, 8.903], [35.43, 10.5, 8.1]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[59.212, -0.5, 4.38], [76.783, 10.5, 8.27]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[83.087, -0.5, 5.16], [91.427, 10.5, 1.937]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[56.104, 10.5, 8.899], [70.996, -0.5, 7.821]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[37.249, -0.5, 6.15], [59.337, 10.5, 2.373]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[94.003, 10.5, 2.463], [103.148, -0.5, 4.832]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[100.129, 10.5, 1.278], [113.328, -0.5, 2.07]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[87.198, 10.5, 5.863], [99.144, -0.5, 1.209]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[58.741, 10.5, 3.971], [75.856, -0.5, 5.735]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[51.666, -0.5, 4.315], [61.751, 10.5, 6.066]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[89.466, -0.5, 3.188], [105.301, 10.5, 6.315]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[5.113, -0.5, 5.105], [14.152, 10.5, 8.227]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[110.086, 10.5, 3.252], [117.93, -0.5, 6.333]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[79.5, -0.5, 7.92], [91.792, 10.5, 2.839]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[26.1, -0.5, 4.589], [35.414, 10.5, 3.858]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[100.072, 10.5, 8.341], [110.896, -0.5, 8.64]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[59.616, -0.5, 3.978], [67.836, 10.5, 8.126]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[75.134, -0.5, 2.415], [96.868, 10.5, 7.18]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[14.619, -0.5, 6.655], [24.788, 10.5, 8.44]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[40.519, 10.5, 5.745], [49.295, -0.5, 1.612]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[18.371, -0.5, 8.29], [34.963, 10.5, 3.106]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[104.058, -0.5, 1.072], [113.24, 10.5, 7.903]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[54.78, 10.5, 1.904], [62.536, -0.5, 5.303]]}
task:
  start: {x: 5, y: 0.5, heading_deg: 90}
  goal: [5, 9.5]
planner:
  type: mcsb
sim:
  max_time: 150
  seed: 1
