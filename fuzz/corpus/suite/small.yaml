name: small
description: "one of each case source"
scenarios:
  - ../scenarios/open_field.yaml
  - {files: "../scenarios/u_*.yaml", family: traps_canonical}
generators:
  - {type: rects, count: 1, seed: 3, params: {width: 5, height: 5, density: 0.05, walls: 0}}
  - {type: mazes, count: 1, seed: 2, params: {cols: 2, rows: 2}}
movingai:
  - {map: movingai/maps/empty-8-8.map, scen: movingai/scen/empty-8-8-random-1.scen, cell_size: 0.3, rows: 1, max_bucket: 9, family: empty}
planners:
  - mcsb
  - {name: bug2-wide, type: bug2, params: {margin: 0.05}}
seeds: {first: 5, count: 2}
limits: {max_time_s: 100, optimal_factor: 5, min_time_s: 10}
