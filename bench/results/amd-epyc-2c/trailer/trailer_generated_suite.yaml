# A check on worlds the trailer work was not measured on while it was made: MCSB on 54
# generated and MovingAI worlds, both kinematics. Run from the repository root:
#   bash scripts/judge-suite.sh bench/results/amd-epyc-2c/trailer/trailer_generated_suite.yaml \
#     --out OUT --no-plots
name: trailer_generated
description: "generalisation check: MCSB on generated and MovingAI worlds, both kinematics"
generators:
  - {type: rects, count: 12, seed: 7, params: {width: 6, height: 6}}
  - {type: indoor, count: 12, seed: 7, params: {width: 8, height: 8}}
  - {type: traps, count: 12, seed: 7}
  - {type: mazes, count: 6, seed: 7, params: {cols: 4, rows: 4}}
movingai:
  - {map: movingai/maps/room-32-32-4.map, cell_size: 0.2, rows: 6, max_bucket: 4}
  - {map: movingai/maps/random-32-32-10.map, cell_size: 0.2, rows: 6, max_bucket: 4}
planners: [mcsb]
seeds: [1]
limits: {max_time_s: 900, optimal_factor: 10, min_time_s: 60}
variants:
  - {name: follow_the_leader}
  - {name: trailer, robot: {kinematics: trailer}}
