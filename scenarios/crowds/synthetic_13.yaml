# Made by scripts/make_crowd_scenes.py: a seeded synthetic crowd, non-reactive discs
# on straight-line paths at 0.5-1.5 m/s crossing an open 10 x 10 m arena (mixed flow,
# 10 pedestrians entering over 120 s; seed 1, case 13).
name: synthetic_13
description: "10 pedestrians, mixed flow, straight-line paths"
world:
  moving:
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[34.62, 8.332, -0.5], [58.187, 1.887, 10.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[4.727, 1.001, 10.5], [24.76, 3.593, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[57.98, 10.5, 5.461], [67.6, -0.5, 7.37]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[64.437, 10.5, 8.401], [72.914, -0.5, 2.802]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[111.482, 5.229, -0.5], [120.206, 8.939, 10.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[76.098, 10.5, 5.23], [88.582, -0.5, 4.616]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[52.937, 10.5, 1.276], [62.632, -0.5, 5.319]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[49, -0.5, 4.826], [57.544, 10.5, 3.244]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[115.193, -0.5, 6.868], [127.717, 10.5, 2.684]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[118.256, 7.588, 10.5], [133.069, 2.747, -0.5]]}
task:
  start: {x: 5, y: 0.5, heading_deg: 90}
  goal: [5, 9.5]
planner:
  type: mcsb
sim:
  max_time: 150
  seed: 1
