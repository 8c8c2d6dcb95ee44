# Malformed on purpose: the planner has no such parameter (line 7).
task:
  start: {x: 0.5, y: 0.5}
  goal: [4, 4]
planner:
  params:
    no_such_param: 1
