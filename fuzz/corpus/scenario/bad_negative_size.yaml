# Malformed on purpose: a negative rectangle length (line 5).
world:
  obstacles:
    - type: rectangle
      size: [-1.0, 0.2]
      center: [2, 2]
task:
  start: {x: 0.5, y: 0.5}
  goal: [4, 4]
