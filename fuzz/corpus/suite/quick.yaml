# CI smoke benchmark: a few canonical scenes, a few generated worlds of every family and a
# few short MovingAI rows, every registered planner. Must finish well under 2 minutes on
# 2 cores in a Release build (docs/benchmarks.md).
name: quick
description: "smoke suite: canonical + generated + MovingAI, every planner"
scenarios:
  - ../scenarios/open_field.yaml
  - ../scenarios/u_trap.yaml
  - ../scenarios/wide_gap.yaml
  - ../scenarios/moving_cross.yaml
generators:
  - {type: rects, count: 1, seed: 1, params: {width: 6, height: 6}}
  - {type: indoor, count: 1, seed: 1, params: {width: 8, height: 8}}
  - {type: traps, count: 1, seed: 1}
  - {type: mazes, count: 1, seed: 1, params: {cols: 4, rows: 4}}
movingai:
  - {map: movingai/maps/room-32-32-4.map, cell_size: 0.2, rows: 2, max_bucket: 4}
  - {map: movingai/maps/random-32-32-10.map, cell_size: 0.2, rows: 2, max_bucket: 4}
planners: all
seeds: [1]
# The same time limits as full.yaml (see there): also capped by each scenario's sim.max_time,
# 600 s by default, so generated and MovingAI cases stop at 600 s at most.
limits: {max_time_s: 900, optimal_factor: 10, min_time_s: 60}
