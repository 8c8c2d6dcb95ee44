# Malformed on purpose: the speed is not a number (line 4).
robot:
  rakes: 4
  speed: abc
task:
  start: {x: 0.5, y: 0.5}
  goal: [4, 4]
