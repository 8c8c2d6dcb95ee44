# Made by scripts/make_crowd_scenes.py: a seeded synthetic crowd, non-reactive discs
# on straight-line paths at 0.5-1.5 m/s crossing an open 10 x 10 m arena (mixed flow,
# 50 pedestrians entering over 120 s; seed 1, case 17).
name: synthetic_17
description: "50 pedestrians, mixed flow, straight-line paths"
world:
  moving:
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[2.873, 3.551, 10.5], [23.734, 6.59, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[114.488, 7.579, 10.5], [124.908, 7.1, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[44.38, 10.5, 6.189], [63.446, -0.5, 4.476]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[77.838, -0.5, 2.204], [87.772, 10.5, 6.687]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[108.964, 10.5, 6.859], [121.62, -0.5, 5.838]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[65.296, 6.089, -0.5], [77.068, 6.246, 10.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[77.276, 8.531, -0.5], [87.407, 3.359, 10.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[62.607, -0.5, 4.631], [72.697, 10.5, 3.466]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[86.093, -0.5, 6.967], [94.01, 10.5, 5.507]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[118.579, -0.5, 5.292], [132.914, 10.5, 1.79]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[1.956, 10.5, 5.711], [20.26, -0.5, 6.963]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[92.029, 8.589, 10.5], [104.253, 3.579, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[35.394, 2.343, 10.5], [43.327, 2.816, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[111.026, 1.148, 10.5], [127.314, 8.69, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[2.743, 2.491, -0.5], [11.056, 4.345, 10.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[8.953, 7.787, -0.5], [17.613, 2.599, 10.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[3.749, 10.5, 2.34], [21.912, -0.5, 6.848]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[88.716, 4.94, -0.5], [102.17, 8.081, 10.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[108.561, 6.82, 10.5], [120.744, 3.193, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[40.032, 7.485, 10.5], [52.913, 5.272, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[87.919, 6.407, -0.5], [103.167, 4.866, 10.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[62.166, -0.5, 8.65], [72.487, 10.5, 5.44]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[80.53, -0.5, 4.858], [88.833, 10.5, 6.972]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[103.835, 1.93, -0.5], [115.798, 5.699, 10.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[24.257, 7.359, -0.5], [32.225, 3.355, 10.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[95.66, 5.475, -0.5], [104.905, 8.818, 10.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[84.677, -0.5, 6.135], [96.548, 10.5, 6.535]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[88.177, 1.078, 10.5], [97.19, 8.329, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[56.035, -0.5, 8.079], [65.594, 10.5, 1.537]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[23.598, 1.951, -0.5], [39.098, 4.531, 10.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[31.695, -0.5, 8.962], [43.463, 10.5, 1.261]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[71.821, 4.419, 10.5], [83.237, 7.941, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[76.464, 4.137, -0.5], [91.191, 4.745, 10.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[40.014, 3.713, 10.5], [49.216, 6.965, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[25.541, -0.5, 6.791], [42.014, 10.5, 3.645]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[60.719, -0.5, 5.517], [72.497, 10.5, 1.991]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[14.495, 3.107, -0.5], [23.178, 2.746, 10.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[59.4, 10.5, 6.398], [75.591, -0.5, 8.961]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[105.945, -0.5, 6.814], [116.347, 10.5, 2.241]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[53.931, 1.195, -0.5], [73.571, 7.801, 10.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[75.355, 5.788, 10.5], [85.489, 5.33, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[75.344, -0.5, 8.577], [87.406, 10.5, 2.917]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[39.747, 10.5, 5.268], [50.922, -0.5, 7.144]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[23.456, -0.5, 3.538], [42.029, 10.5, 7.097]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[11.289, 8.433, 10.5], [33.371, 4.249, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[10.953, 7.845, 10.5], [20.282, 3.07, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[16.806, 10.5, 5.003], [27.268, -0.5, 1.299]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[99.702, -0.5, 2.266], [110.456, 10.5, 3.578]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[22.903, -0.5, 7.3], [33.06, 10.5, 2.119]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[93.403, 10.5, 5.459], [107.286, -0.5, 4.057]]}
task:
  start: {x: 5, y: 0.5, heading_deg: 90}
  goal: [5, 9.5]
planner:
  type: mcsb
sim:
  max_time: 150
  seed: 1
