# Made by scripts/make_crowd_scenes.py: a seeded synthetic crowd, non-reactive discs
# on straight-line paths at 0.5-1.5 m/s crossing an open 10 x 10 m arena (mixed flow,
# 25 pedestrians entering over 120 s; seed 1, case 15).
name: synthetic_15
description: "25 pedestrians, mixed flow, straight-line paths"
world:
  moving:
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[95.226, 6.059, -0.5], [102.694, 6.767, 10.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[66.953, 6.296, 10.5], [74.456, 5.203, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[60.061, -0.5, 6.795], [79.162, 10.5, 7.743]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[87.691, 1.691, -0.5], [97.391, 6.326, 10.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[24.345, 5.442, 10.5], [32.729, 6.445, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[103.081, 10.5, 5.692], [110.959, -0.5, 8.729]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[103.252, 10.5, 7.122], [116.526, -0.5, 2.019]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[96.177, 7.422, 10.5], [115.365, 4.221, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[81.973, 5.137, -0.5], [93.099, 5.443, 10.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[58.008, 8.094, 10.5], [67.815, 3.945, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[98.301, 4.019, 10.5], [108.617, 3.964, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[29.7, -0.5, 4.492], [40.395, 10.5, 1.361]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[98.173, 10.5, 4.206], [109.184, -0.5, 1.16]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[118.079, -0.5, 4.951], [125.917, 10.5, 4.566]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[69.483, 10.5, 2.848], [76.921, -0.5, 2.849]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[44.1, 7.192, 10.5], [54.762, 3.08, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[69.806, 6.267, -0.5], [77.724, 6.233, 10.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[24.278, 4.107, -0.5], [37.581, 1.379, 10.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[19.932, 10.5, 5.448], [33.287, -0.5, 2.602]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[87.87, -0.5, 6.096], [100.596, 10.5, 1.544]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[53.596, 10.5, 1.52], [62.28, -0.5, 3.01]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[18.377, 7.133, -0.5], [32.174, 2.261, 10.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[19.847, 4.943, -0.5], [29.814, 8.489, 10.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[80.071, -0.5, 8.099], [88.482, 10.5, 6.431]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[94.038, -0.5, 7.266], [108.661, 10.5, 1.413]]}
task:
  start: {x: 5, y: 0.5, heading_deg: 90}
  goal: [5, 9.5]
planner:
  type: mcsb
sim:
  max_time: 150
  seed: 1
