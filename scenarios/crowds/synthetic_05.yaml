# Made by scripts/make_crowd_scenes.py: a seeded synthetic crowd, non-reactive discs
# on straight-line paths at 0.5-1.5 m/s crossing an open 10 x 10 m arena (cross flow,
# 50 pedestrians entering over 120 s; seed 1, case 5).
name: synthetic_05
description: "50 pedestrians, cross flow, straight-line paths"
world:
  moving:
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[68.455, 10.5, 8.344], [80.876, -0.5, 7.956]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[104.065, 10.5, 4.681], [112.156, -0.5, 7.907]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[72.301, -0.5, 8.919], [81.501, 10.5, 3.575]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[112.821, 10.5, 7.147], [122.785, -0.5, 3.783]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[44.175, -0.5, 1.816], [56.597, 10.5, 2.396]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[36.998, -0.5, 6.417], [45.911, 10.5, 8.004]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[104.737, 10.5, 8.356], [113.042, -0.5, 4.274]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[75.18, 10.5, 6.286], [83.593, -0.5, 1.62]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[64.037, -0.5, 6.065], [84.05, 10.5, 5.006]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[8.837, -0.5, 5.132], [26.126, 10.5, 8.453]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[89.057, 10.5, 6.323], [98.618, -0.5, 4.821]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[26.075, 10.5, 5.891], [41.407, -0.5, 7.355]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[10.191, -0.5, 4.188], [19.231, 10.5, 3.467]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[2.51, 10.5, 8.672], [11.729, -0.5, 1.12]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[100.188, -0.5, 8.723], [114.277, 10.5, 2.685]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[67.09, 10.5, 6.863], [74.835, -0.5, 5.212]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[71.524, -0.5, 7.515], [87.296, 10.5, 6.613]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[60.127, -0.5, 7.958], [71.279, 10.5, 1.365]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[11.92, 10.5, 1.42], [23.299, -0.5, 8.197]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[63.735, -0.5, 7.835], [80.679, 10.5, 2.736]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[37.72, 10.5, 4.188], [47.543, -0.5, 8.505]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[43.16, -0.5, 8.672], [56.173, 10.5, 6.932]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[87.183, -0.5, 8.438], [102.306, 10.5, 2.257]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[33.389, -0.5, 1.716], [45.106, 10.5, 5.101]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[107.847, 10.5, 3.286], [118.082, -0.5, 6.845]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[71.502, -0.5, 2.07], [89.147, 10.5, 4.941]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[111.758, 10.5, 8.926], [128.432, -0.5, 2.863]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[73.717, 10.5, 5.635], [82.649, -0.5, 3.519]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[49.335, -0.5, 1.798], [65.461, 10.5, 4.552]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[58.942, 10.5, 6.781], [69.256, -0.5, 8.85]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[56.414, 10.5, 8.635], [76.685, -0.5, 1.027]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[111.224, -0.5, 1.223], [126.047, 10.5, 5.652]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[63.072, -0.5, 3.091], [76.248, 10.5, 6.408]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[55.226, -0.5, 7.595], [62.779, 10.5, 8.946]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[9.312, 10.5, 3.377], [18.278, -0.5, 6.609]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[100.294, 10.5, 1.836], [114.908, -0.5, 2.514]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[63.133, 10.5, 6.091], [72.639, -0.5, 8.397]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[8.846, 10.5, 8.31], [16.72, -0.5, 6.722]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[65.501, 10.5, 6.099], [72.863, -0.5, 6.388]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[63.114, -0.5, 5.162], [76.068, 10.5, 3.111]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[114.869, 10.5, 6.165], [122.37, -0.5, 6.597]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[73.268, -0.5, 2.38], [95.194, 10.5, 5.388]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[56.454, 10.5, 2.725], [64.029, -0.5, 2.641]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[39.912, 10.5, 6.134], [52.125, -0.5, 8.565]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[105.724, 10.5, 6.377], [114.999, -0.5, 6.214]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[20.082, -0.5, 4.6], [29.435, 10.5, 8.956]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[3.985, 10.5, 7.166], [13.668, -0.5, 2.69]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[0.232, -0.5, 4.937], [15.715, 10.5, 8.719]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[3.967, 10.5, 4.748], [15.651, -0.5, 8.746]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[109.209, 10.5, 1.072], [120.194, -0.5, 1.129]]}
task:
  start: {x: 5, y: 0.5, heading_deg: 90}
  goal: [5, 9.5]
planner:
  type: mcsb
sim:
  max_time: 150
  seed: 1
