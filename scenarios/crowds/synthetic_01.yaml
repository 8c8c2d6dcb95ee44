# Made by scripts/make_crowd_scenes.py: a seeded synthetic crowd, non-reactive discs
# on straight-line paths at 0.5-1.5 m/s crossing an open 10 x 10 m arena (cross flow,
# 10 pedestrians entering over 120 s; seed 1, case 1).
name: synthetic_01
description: "10 pedestrians, cross flow, straight-line paths"
world:
  moving:
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[96.484, 10.5, 5.895], [113.293, -0.5, 5.061]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[97.732, -0.5, 1.614], [105.558, 10.5, 4.499]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[3.457, 10.5, 5.693], [17.823, -0.5, 2.687]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[53.849, 10.5, 7.243], [61.302, -0.5, 7.917]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[85.745, -0.5, 1.183], [106.063, 10.5, 7.223]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[111.187, 10.5, 2.072], [122.912, -0.5, 4.898]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[39.601, 10.5, 8.237], [52.081, -0.5, 3.741]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[40.492, -0.5, 1.502], [50.365, 10.5, 6.475]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[21.644, 10.5, 1.656], [33.221, -0.5, 5.023]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[113.412, -0.5, 7.05], [122.341, 10.5, 8.142]]}
task:
  start: {x: 5, y: 0.5, heading_deg: 90}
  goal: [5, 9.5]
planner:
  type: mcsb
sim:
  max_time: 150
  seed: 1
