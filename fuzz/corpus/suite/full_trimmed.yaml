# The full benchmark: every canonical scene in scenarios/ (static and moving; invalid/ is a
# subfolder and not matched), 200 generated indoor floors, and 100 rows sampled from the
# .scen file of every MovingAI map in the data folder, with every registered planner.
# Per-run time limits (simulated): 10 x (optimal length / speed), at least 60 s, but never
# above 900 s nor above the scenario's own sim.max_time (600 s by default; generated and
# MovingAI cases set none, so they stop at 600 s at most; scene files set 100..900 s). Bug
# planners turn in place (1 rad/s) and pan the sensor, so a limit of 4 x the straight-driving
# time cut off runs that were still making progress (on a 1/50 shard: MCSB 45 -> 55 of 57
# reached going from 4 x to 10 x, at the same wall time). MovingAI rows up to bucket 9
# (optimal paths under 40 cells = 8 m at 0.2 m per cell) keep a run short. Measured cost and
# the time estimate: docs/benchmarks.md.
name: full
description: "canonical scenes + 200 indoor floors + 100 rows of every MovingAI map, every planner"
scenarios:
  - ../scenarios/*.yaml
generators:
  - {type: indoor, count: 2, seed: 1}
movingai:
  - {map: "movingai/maps/*.map", cell_size: 0.2, rows: 2, max_bucket: 9}
planners: all
seeds: [1]
limits: {max_time_s: 900, optimal_factor: 10, min_time_s: 60}
