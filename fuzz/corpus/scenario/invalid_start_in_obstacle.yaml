# Invalid on purpose: the chain behind the head crosses the box (rejected at task.start).
name: start_in_obstacle
world:
  obstacles:
    - {type: rectangle, center: [1.0, 0.8], size: [0.4, 0.4]}
task:
  start: {x: 1.0, y: 1.1, heading_deg: 90}
  goal: [1.0, 3.0]
