# Made by scripts/make_crowd_scenes.py: a seeded synthetic crowd, non-reactive discs
# on straight-line paths at 0.5-1.5 m/s crossing an open 10 x 10 m arena (counter flow,
# 25 pedestrians entering over 120 s; seed 1, case 8).
name: synthetic_08
description: "25 pedestrians, counter flow, straight-line paths"
world:
  moving:
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[85.778, 8.475, 10.5], [98.611, 6.43, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[10.752, 8.394, 10.5], [19.685, 7.968, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[86.63, 8.856, 10.5], [101.082, 2.402, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[104.907, 5.52, 10.5], [114.694, 6.521, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[68.899, 2.408, 10.5], [77.45, 1.706, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[68.593, 6.629, 10.5], [86.952, 8.422, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[8.324, 2.638, 10.5], [15.75, 3.326, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[82.378, 4.783, 10.5], [93.678, 7.635, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[88.381, 6.107, 10.5], [98.392, 2.548, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[43.496, 5.532, 10.5], [64.774, 2.483, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[58.204, 5.865, 10.5], [74.861, 8.724, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[39.294, 5.868, 10.5], [49.975, 3.727, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[84.643, 6.325, 10.5], [93.676, 8.674, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[64.021, 1.519, 10.5], [74.3, 2.748, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[3.909, 3.715, 10.5], [15.342, 1.614, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[85.264, 2.173, 10.5], [102.472, 2.301, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[110.034, 2.058, 10.5], [129.153, 1.428, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[1.93, 5.717, 10.5], [9.995, 4.325, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[112.878, 7.59, 10.5], [127.872, 8.11, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[60.497, 1.408, 10.5], [70.503, 6.527, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[92.132, 1.445, 10.5], [102.916, 2.213, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[98.416, 1.491, 10.5], [108.786, 4.065, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[40.981, 1.788, 10.5], [53.445, 4.324, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[106.123, 1.214, 10.5], [116.325, 6.551, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[63.685, 6.05, 10.5], [81.762, 1.884, -0.5]]}
task:
  start: {x: 5, y: 0.5, heading_deg: 90}
  goal: [5, 9.5]
planner:
  type: mcsb
sim:
  max_time: 150
  seed: 1
