# Made by scripts/make_crowd_scenes.py: a seeded synthetic crowd, non-reactive discs
# on straight-line paths at 0.5-1.5 m/s crossing an open 10 x 10 m arena (counter flow,
# 10 pedestrians entering over 120 s; seed 1, case 7).
name: synthetic_07
description: "10 pedestrians, counter flow, straight-line paths"
world:
  moving:
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[104.607, 5.932, 10.5], [117.651, 6.158, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[27.216, 3.946, 10.5], [35.678, 2.419, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[48.172, 7.534, 10.5], [56.073, 4.984, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[46.399, 5.283, 10.5], [65.534, 7.162, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[36.896, 3.334, 10.5], [44.947, 3.629, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[57.973, 1.436, 10.5], [65.743, 4.459, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[23.379, 3.263, 10.5], [39.735, 8.838, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[19.224, 3.768, 10.5], [33.211, 7.972, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[30.658, 3.836, 10.5], [38.068, 4.614, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[82.771, 6.389, 10.5], [97.603, 5.609, -0.5]]}
task:
  start: {x: 5, y: 0.5, heading_deg: 90}
  goal: [5, 9.5]
planner:
  type: mcsb
sim:
  max_time: 150
  seed: 1
