# Malformed on purpose: task.goal is required (reported at the task, line 3).
name: missing_goal
task:
  start: {x: 0.5, y: 0.5, heading_deg: 90}
