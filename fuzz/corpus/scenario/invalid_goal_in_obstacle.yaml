# Invalid on purpose: the goal lies inside the circle (rejected at task.goal).
name: goal_in_obstacle
world:
  obstacles:
    - {type: circle, center: [2.0, 3.0], radius: 0.3}
task:
  start: {x: 2.0, y: 0.5, heading_deg: 90}
  goal: [2.1, 3.1]
