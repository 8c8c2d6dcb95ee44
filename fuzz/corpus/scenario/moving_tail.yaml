# A 0.2 x 0.2 m box crossing the route from the left at 0.25 m/s just after the head has
# passed: the head is clear but the box would hit the rear of the chain.
# Timing: the head reaches y = 2.5 at t = 10 s (0.2 m/s from y = 0.5). The last rake is
# 0.325 m behind the head, on y = 2.5 at t = 10 + 0.325 / 0.2 = 11.6 s; the box centre is
# at x = 2.5 then: start x = 2.5 - 0.25 * 11.6 = -0.4. The box (y 2.4 .. 2.6) first reaches
# the chain's left side (x = 2.47) at t = 11.08 s, when the head body (y_head - 0.025 =
# 2.69) and rake 1 (2.63) are already past it; rakes 2 .. 5 are in its way. (Crossing only
# 1 s after the head would still clip the head's rear corner with this box.)
name: moving_tail
description: "A box crosses just behind the head: it would hit the chain's rear rakes"
world:
  moving:
    - shape: {type: rectangle, size: [0.2, 0.2]}
      motion: {type: constant, start: [-0.4, 2.5], velocity: [0.25, 0.0]}
task:
  start: {x: 2.5, y: 0.5, heading_deg: 90}
  goal: [2.5, 4.5]
planner:
  type: mcsb
sim:
  max_time: 100
  seed: 1
