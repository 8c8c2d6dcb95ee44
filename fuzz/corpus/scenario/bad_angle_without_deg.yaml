# Malformed on purpose: angles are only accepted under *_deg keys (line 3).
task:
  start: {x: 0.5, y: 0.5, heading: 1.57}
  goal: [4, 4]
