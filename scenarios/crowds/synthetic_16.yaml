# Made by scripts/make_crowd_scenes.py: a seeded synthetic crowd, non-reactive discs
# on straight-line paths at 0.5-1.5 m/s crossing an open 10 x 10 m arena (mixed flow,
# 50 pedestrians entering over 120 s; seed 1, case 16).
name: synthetic_16
description: "50 pedestrians, mixed flow, straight-line paths"
world:
  moving:
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[51.32, -0.5, 6.311], [72.622, 10.5, 4.293]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[83.218, 10.5, 8.13], [96.84, -0.5, 1.577]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[37.816, 5.593, -0.5], [47.204, 7.364, 10.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[32.157, 10.5, 1.441], [44.389, -0.5, 8.962]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[1.34, 4.712, 10.5], [14.074, 8.76, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[33.931, -0.5, 2.128], [41.784, 10.5, 3.403]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[7.197, 4.857, -0.5], [16.263, 2.871, 10.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[108.378, 2.343, 10.5], [118.127, 8.941, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[40.967, 10.5, 7.408], [49.252, -0.5, 8.534]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[105.525, -0.5, 3.836], [116.972, 10.5, 2.221]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[105.806, -0.5, 1.338], [116.448, 10.5, 7.802]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[56.403, -0.5, 3.419], [64.499, 10.5, 3.632]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[80.141, -0.5, 7.775], [97.742, 10.5, 3.629]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[79.319, -0.5, 6.752], [87.527, 10.5, 2.793]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[90.183, 3.989, 10.5], [99.521, 7.522, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[61.584, -0.5, 6.072], [71.58, 10.5, 1.563]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[73.212, 4.274, -0.5], [81.022, 5.296, 10.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[28.952, 1.162, 10.5], [37.191, 3.112, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[21.832, -0.5, 5.28], [31.233, 10.5, 2.315]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[89.185, 10.5, 4.283], [100.71, -0.5, 5.14]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[17.198, 1.34, -0.5], [32.087, 6.936, 10.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[102.993, 8.419, -0.5], [121.234, 4.189, 10.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[45.202, -0.5, 6.164], [56.712, 10.5, 1.53]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[92.694, 5.535, -0.5], [101.018, 7.967, 10.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[96.08, 4.006, -0.5], [118.538, 8.353, 10.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[88.795, -0.5, 6.064], [99.614, 10.5, 2.482]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[0.141, -0.5, 1.871], [13.406, 10.5, 4.385]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[56.618, 10.5, 5.073], [76.19, -0.5, 3.607]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[99.952, 10.5, 7.13], [109.067, -0.5, 1.082]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[10.411, -0.5, 7.11], [25.492, 10.5, 4.811]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[52.815, 4.602, 10.5], [60.724, 4.046, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[82.093, 6.376, -0.5], [96.056, 5.307, 10.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[45.523, 6.68, -0.5], [57.006, 7.655, 10.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[76.88, 1.945, -0.5], [87.164, 1.648, 10.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[4.282, -0.5, 2.069], [25.39, 10.5, 8.39]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[115.29, -0.5, 5.432], [122.874, 10.5, 4.589]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[81.934, -0.5, 7.967], [96.854, 10.5, 2.639]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[20.219, -0.5, 5.44], [33.774, 10.5, 3.539]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[103.925, -0.5, 2.476], [114.987, 10.5, 4.661]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[113.062, 2.509, 10.5], [121.76, 4.802, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[22.043, -0.5, 4.042], [34.643, 10.5, 8.047]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[72.286, 8.807, -0.5], [80.966, 4.751, 10.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[94.374, 10.5, 8.577], [106.97, -0.5, 8.92]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[20.737, 6.125, 10.5], [31.275, 1.565, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[26.693, 6.475, 10.5], [38.128, 5.228, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[8.155, 4.949, 10.5], [19.12, 4.798, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[111.527, 5.106, -0.5], [127.096, 1.938, 10.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[62.936, 6.241, 10.5], [72.016, 7.078, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[50.278, -0.5, 5.582], [58.258, 10.5, 1.921]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[84.96, 4.781, -0.5], [93.205, 1.94, 10.5]]}
task:
  start: {x: 5, y: 0.5, heading_deg: 90}
  goal: [5, 9.5]
planner:
  type: mcsb
sim:
  max_time: 150
  seed: 1
