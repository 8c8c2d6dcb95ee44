# Malformed on purpose: the body is narrower than the wheel track (line 3).
robot:
  rake: {half_track: 0.05, width: 0.06}
task:
  start: {x: 0.5, y: 0.5}
  goal: [4, 4]
