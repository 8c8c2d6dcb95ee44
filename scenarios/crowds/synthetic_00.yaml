# Made by scripts/make_crowd_scenes.py: a seeded synthetic crowd, non-reactive discs
# on straight-line paths at 0.5-1.5 m/s crossing an open 10 x 10 m arena (cross flow,
# 10 pedestrians entering over 120 s; seed 1, case 0).
name: synthetic_00
description: "10 pedestrians, cross flow, straight-line paths"
world:
  moving:
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[37.42, -0.5, 8.604], [46.222, 10.5, 2.153]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[3.307, 10.5, 7.622], [14.262, -0.5, 4.274]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[36.383, 10.5, 5.305], [45.018, -0.5, 3.638]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[31.478, -0.5, 2.072], [47.411, 10.5, 4.225]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[115.399, -0.5, 3.243], [122.91, 10.5, 4.882]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[116.391, -0.5, 5.33], [133.346, 10.5, 3.215]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[73.56, -0.5, 1.927], [82.745, 10.5, 5.988]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[7.482, 10.5, 1.317], [19.652, -0.5, 5.229]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[100.786, -0.5, 7.821], [115.513, 10.5, 5.744]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[98.355, 10.5, 5.087], [115.594, -0.5, 7.024]]}
task:
  start: {x: 5, y: 0.5, heading_deg: 90}
  goal: [5, 9.5]
planner:
  type: mcsb
sim:
  max_time: 150
  seed: 1
