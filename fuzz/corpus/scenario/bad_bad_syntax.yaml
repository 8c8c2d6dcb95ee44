# Malformed on purpose: an unclosed flow list (the parser stops at line 5).
task:
  start: {x: 0.5, y: 0.5}
  goal: [4, 4
  goal_tolerance: 0.1
