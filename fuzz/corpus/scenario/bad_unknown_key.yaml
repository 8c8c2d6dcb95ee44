# Malformed on purpose: 'sise' is not a key of a rectangle (line 6).
world:
  obstacles:
    - {type: circle, center: [1, 1], radius: 0.2}
    - type: rectangle
      sise: [1.0, 0.2]
      center: [2, 2]
task:
  start: {x: 0.5, y: 0.5}
  goal: [4, 4]
