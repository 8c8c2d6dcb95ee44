# Malformed on purpose: the number of rakes must be an integer (line 3).
robot:
  rakes: 6.5
task:
  start: {x: 0.5, y: 0.5}
  goal: [4, 4]
