# Malformed on purpose: a bow-tie polygon (its edges cross; line 5).
world:
  obstacles:
    - type: polygon
      vertices: [[1, 1], [3, 3], [3, 1], [1, 2]]
task:
  start: {x: 0.5, y: 0.5}
  goal: [4, 4]
