# Made by scripts/make_crowd_scenes.py: a seeded synthetic crowd, non-reactive discs
# on straight-line paths at 0.5-1.5 m/s crossing an open 10 x 10 m arena (counter flow,
# 50 pedestrians entering over 120 s; seed 1, case 11).
name: synthetic_11
description: "50 pedestrians, counter flow, straight-line paths"
world:
  moving:
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[74.728, 5.002, 10.5], [84.456, 6.696, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[49, 6.005, 10.5], [59.384, 1.194, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[19.648, 6.948, 10.5], [40.289, 3.502, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[93.402, 1.476, 10.5], [107.631, 4.325, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[3.119, 1.752, 10.5], [11.23, 2.173, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[108.838, 7.341, 10.5], [121.756, 1.991, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[39.274, 4.593, 10.5], [54.276, 2.668, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[89.634, 7.979, 10.5], [99.743, 2.003, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[3.61, 5.214, 10.5], [11.933, 4.925, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[38.709, 2.609, 10.5], [53.946, 5.322, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[111.755, 6.868, 10.5], [128.933, 3.001, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[103.131, 7.09, 10.5], [113.573, 5.686, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[13.811, 6.665, 10.5], [28.511, 4.9, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[21.846, 7.94, 10.5], [32.602, 1.051, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[76.236, 6.162, 10.5], [83.913, 6.909, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[81.55, 1.01, 10.5], [90.765, 6.95, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[108.394, 3.278, 10.5], [122.755, 3.246, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[115.897, 2.84, 10.5], [127.666, 4.053, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[55.699, 5.722, 10.5], [66.855, 5.724, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[87.86, 8.802, 10.5], [102.516, 7.839, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[56.376, 1.583, 10.5], [68.942, 3.54, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[28.313, 5.311, 10.5], [37.02, 3.125, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[84.407, 4.435, 10.5], [104.959, 4.904, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[44.639, 1.044, 10.5], [54.209, 1.516, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[13.893, 4.87, 10.5], [22.584, 6.717, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[55.55, 3.777, 10.5], [67.269, 7.703, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[82.789, 6.969, 10.5], [96.41, 5.064, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[111.105, 4.371, 10.5], [131.184, 3.864, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[71.712, 1.385, 10.5], [86.418, 7.504, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[67.9, 5.365, 10.5], [77.588, 3.376, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[79.211, 5.501, 10.5], [91.306, 4.445, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[47.023, 2.331, 10.5], [63.426, 8.457, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[91.716, 3.79, 10.5], [106.318, 1.088, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[94.888, 5.041, 10.5], [103.686, 8.116, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[114.485, 6.212, 10.5], [126.11, 7.168, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[51.622, 1.194, 10.5], [60.017, 3.827, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[104.848, 8.685, 10.5], [119.114, 5.332, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[65.76, 8.637, 10.5], [80.074, 8.159, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[84.777, 7.823, 10.5], [94.934, 7.556, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[82.694, 5.837, 10.5], [96.421, 2.643, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[54.635, 6.976, 10.5], [67.498, 4.969, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[84.226, 6.077, 10.5], [102.977, 1.081, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[6.053, 3.279, 10.5], [21.797, 2.486, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[49.153, 7.352, 10.5], [61.393, 5.802, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[80.131, 1.075, 10.5], [101.515, 6.787, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[58.637, 6.389, 10.5], [67.822, 5.122, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[16.025, 1.812, 10.5], [34.061, 5.866, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[95.951, 8.854, 10.5], [108.374, 7.246, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[26.244, 7.898, 10.5], [34.694, 6.151, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[81.986, 4.525, 10.5], [89.771, 8.092, -0.5]]}
task:
  start: {x: 5, y: 0.5, heading_deg: 90}
  goal: [5, 9.5]
planner:
  type: mcsb
sim:
  max_time: 150
  seed: 1
