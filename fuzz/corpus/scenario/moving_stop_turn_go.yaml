# A waypoint obstacle (0.3 x 0.2 m) that stops, waits, turns in place and goes on (the
# paper's stop-turn-go assumption), crossing the route (2.5, 0.5) -> (2.5, 4.5) diagonally.
# Timing at 0.25 m/s, turns at 90 deg/s, dwell [2, 1, 1.5, 0] s:
#   t 0 .. 2      waits at P0 (0.8, 2.0)
#   t 2 .. 6      P0 -> P1 (1.8, 2.0), 1.0 m
#   t 6 .. 7      waits at P1
#   t 7 .. 7.33   turns 29.7 deg left to face P2
#   t 7.33 .. 13.78  P1 -> P2 (3.2, 2.8), 1.61 m; on the route (x = 2.5, y = 2.4) at t = 10.56
#   then waits at P2, turns back to 0 deg, and goes on to P3 (4.2, 2.8)
# The head (0.2 m/s) is on y = 2.4 at t = 9.5 s, so the chain is still crossing when the box
# arrives. The first dwell was chosen by measurement: with planner.params.dynamic: 0 the
# chain is hit (rake 2 at t = 9.6 s); with the moving-obstacle logic it reaches the goal.
# Its velocity changes (stops, turns) are what a constant-velocity prediction gets wrong.
name: moving_stop_turn_go
description: "A waypoint obstacle that stops, turns and goes, crossing the route"
world:
  moving:
    - shape: {type: rectangle, size: [0.3, 0.2]}
      motion:
        type: waypoints
        points: [[0.8, 2.0], [1.8, 2.0], [3.2, 2.8], [4.2, 2.8]]
        speed: 0.25
        dwell: [2.0, 1.0, 1.5, 0.0]
        turn_rate_deg: 90
        loop: false
task:
  start: {x: 2.5, y: 0.5, heading_deg: 90}
  goal: [2.5, 4.5]
planner:
  type: mcsb
sim:
  max_time: 100
  seed: 1
