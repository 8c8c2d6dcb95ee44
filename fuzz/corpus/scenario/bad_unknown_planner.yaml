# Malformed on purpose: no planner has this name (line 6).
task:
  start: {x: 0.5, y: 0.5}
  goal: [4, 4]
planner:
  type: no_such_planner
