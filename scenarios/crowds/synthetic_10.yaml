# Made by scripts/make_crowd_scenes.py: a seeded synthetic crowd, non-reactive discs
# on straight-line paths at 0.5-1.5 m/s crossing an open 10 x 10 m arena (counter flow,
# 50 pedestrians entering over 120 s; seed 1, case 10).
name: synthetic_10
description: "50 pedestrians, counter flow, straight-line paths"
world:
  moving:
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[60.202, 2.471, 10.5], [73.042, 3.682, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[110.872, 7.834, 10.5], [131.957, 3.545, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[75.27, 5.566, 10.5], [83.705, 6.302, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[52.22, 2.611, 10.5], [60.542, 6.018, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[17.759, 5.279, 10.5], [28.529, 2.384, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[33.364, 5.052, 10.5], [49.507, 6.37, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[49.884, 7.231, 10.5], [60.485, 2.002, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[96.859, 6.158, 10.5], [114.756, 3.105, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[43.786, 3.725, 10.5], [53.669, 8.692, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[47.208, 3.471, 10.5], [56.214, 6.306, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[34.017, 5.52, 10.5], [42.041, 8.277, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[86.226, 6.133, 10.5], [103.485, 1.99, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[104.539, 7.29, 10.5], [122.153, 5.468, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[82.283, 6.171, 10.5], [91.02, 4.185, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[110.059, 7.427, 10.5], [119.955, 3.597, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[18.209, 3.643, 10.5], [29.669, 1.565, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[47.271, 8.765, 10.5], [56.096, 5.393, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[12.55, 3.794, 10.5], [21.124, 4.753, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[109.276, 6.75, 10.5], [119.711, 5.745, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[43.617, 4.608, 10.5], [54.307, 7.99, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[65.153, 4.61, 10.5], [78.693, 4.928, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[96.675, 8.93, 10.5], [110.328, 8.612, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[37.009, 1.805, 10.5], [51.64, 4.323, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[33.543, 4.207, 10.5], [53.632, 5.157, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[90.486, 3.737, 10.5], [104.738, 1.863, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[60.818, 5.77, 10.5], [70.218, 6.937, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[104.018, 4.71, 10.5], [115.526, 6.758, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[42.35, 6.739, 10.5], [56.748, 4.563, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[74.005, 1.399, 10.5], [84.816, 4.77, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[39.708, 3.097, 10.5], [48.15, 4.116, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[119.859, 3.981, 10.5], [129.345, 5.463, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[105.162, 3.303, 10.5], [113.823, 8.928, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[8.763, 7.739, 10.5], [17.047, 7.443, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[108.653, 3.997, 10.5], [129.287, 6.926, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[96.254, 8.327, 10.5], [104.387, 5.046, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[27.375, 3.739, 10.5], [36.249, 5.124, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[83.588, 5.197, 10.5], [93.199, 8.147, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[93.868, 1.405, 10.5], [103.845, 7.381, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[61.882, 3.114, 10.5], [72.498, 2.271, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[69.949, 4.378, 10.5], [78.222, 2.248, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[38.616, 6.443, 10.5], [46.171, 4.802, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[58.469, 2.867, 10.5], [70.143, 1.752, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[16.99, 5.32, 10.5], [28.251, 7.761, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[16.322, 7.591, 10.5], [27.612, 3.685, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[95.779, 8.564, 10.5], [106.452, 7.167, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[16.784, 6.511, 10.5], [28.178, 1.866, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[105.36, 4.284, 10.5], [118.956, 5.303, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[56.275, 8.519, 10.5], [74.318, 5.264, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[27.328, 8.81, 10.5], [38.4, 4.888, -0.5]]}
    - shape: {type: circle, radius: 0.25}
      motion: {type: track, samples: [[99.01, 6.45, 10.5], [108.044, 2.899, -0.5]]}
task:
  start: {x: 5, y: 0.5, heading_deg: 90}
  goal: [5, 9.5]
planner:
  type: mcsb
sim:
  max_time: 150
  seed: 1
