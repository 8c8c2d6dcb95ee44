# Malformed on purpose: the seed must be a non-negative integer (line 6).
task:
  start: {x: 0.5, y: 0.5}
  goal: [4, 4]
sim:
  seed: -3
