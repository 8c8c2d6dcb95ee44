# Made by scripts/make_crowd_scenes.py: a seeded synthetic crowd, non-reactive discs
# on straight-line paths at 0.5-1.5 m/s crossing an open 10 x 10 m arena (cross flow,
# 50 pedestrians entering over 120 s; seed 1, case 4).
name: synthetic_04
description: "50 pedestrians, cross flow, straight-line paths"
world:
  moving:
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[100.329, 10.5, 7.802], [111.123, -0.5, 8.379]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[25.526, -0.5, 2.072], [48.314, 10.5, 5.044]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[13.433, -0.5, 5.912], [34.764, 10.5, 6.852]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[71.695, 10.5, 4.729], [83.087, -0.5, 7.639]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[76.839, -0.5, 4.589], [88.268, 10.5, 7.829]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[13.377, -0.5, 8.913], [22.12, 10.5, 4.89]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[12.339, -0.5, 7.683], [28.188, 10.5, 7.494]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[29.784, -0.5, 8.804], [38.783, 10.5, 6.523]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[18.322, 10.5, 2.54], [26.315, -0.5, 6.308]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[12.134, 10.5, 2.727], [25.631, -0.5, 4.778]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[47.31, -0.5, 5.018], [66.531, 10.5, 8.945]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[93.802, 10.5, 7.321], [101.503, -0.5, 4.366]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[61.722, 10.5, 5.122], [73.179, -0.5, 6.522]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[3.147, 10.5, 3.573], [14.683, -0.5, 7.597]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[22.83, -0.5, 5.429], [30.835, 10.5, 8.579]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[52.577, 10.5, 1.05], [74.48, -0.5, 3.596]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[46.764, 10.5, 8.941], [55.055, -0.5, 4.183]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[98.577, -0.5, 6.693], [110.377, 10.5, 3.643]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[51.849, -0.5, 6.088], [63.307, 10.5, 1.095]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[4.33, 10.5, 5.26], [20.321, -0.5, 1.783]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[72.469, -0.5, 5.403], [90.316, 10.5, 3.333]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[118.282, 10.5, 3.792], [129.588, -0.5, 7.641]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[77.556, -0.5, 7.573], [85.349, 10.5, 4.47]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[56.059, 10.5, 1.757], [65.053, -0.5, 7.463]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[58.999, -0.5, 1.44], [73.505, 10.5, 5.306]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[40.417, 10.5, 4.598], [50.682, -0.5, 4.071]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[41.755, 10.5, 8.106], [55.19, -0.5, 4.279]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[9.911, 10.5, 1.293], [21.826, -0.5, 5.811]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[43.317, 10.5, 1.667], [58.677, -0.5, 3.227]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[93.782, 10.5, 5.807], [103.488, -0.5, 2.424]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[36.689, -0.5, 8.542], [48.859, 10.5, 6.101]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[16.951, 10.5, 6.43], [24.947, -0.5, 5.48]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[35.168, -0.5, 3.551], [42.908, 10.5, 2.065]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[79.278, 10.5, 5.705], [92.425, -0.5, 8.448]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[53.012, 10.5, 8.47], [61.543, -0.5, 5.048]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[76.776, -0.5, 4.79], [86.454, 10.5, 5.958]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[85.191, -0.5, 8.979], [96.761, 10.5, 6.67]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[17.445, -0.5, 8.176], [29.317, 10.5, 6.988]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[26.343, -0.5, 3.347], [42.376, 10.5, 6.86]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[3.023, -0.5, 3.985], [10.776, 10.5, 1.286]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[105.388, 10.5, 6.326], [114.946, -0.5, 6.689]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[36.563, -0.5, 8.016], [55.357, 10.5, 4.067]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[95.503, -0.5, 3.682], [103.887, 10.5, 8.859]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[42.834, -0.5, 6.853], [51.103, 10.5, 7.192]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[99.588, -0.5, 4.973], [107.858, 10.5, 5.873]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[68.219, -0.5, 2.05], [83.377, 10.5, 8.009]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[114.729, 10.5, 8.913], [129.28, -0.5, 7.651]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[6.079, -0.5, 8.529], [17.156, 10.5, 8.614]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[14.07, -0.5, 5.936], [21.824, 10.5, 6.158]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[63.829, -0.5, 7.898], [71.474, 10.5, 5.621]]}
task:
  start: {x: 5, y: 0.5, heading_deg: 90}
  goal: [5, 9.5]
planner:
  type: mcsb
sim:
  max_time: 150
  seed: 1
