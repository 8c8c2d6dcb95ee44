# The crowd suite's 96 cases (suites/crowds.yaml) with MCSB at its defaults, its sensor as
# shipped (180 degrees) and all round (360): issue 11 asks that MCSB, seeing behind, is not
# hit from behind. BENCHMARKS.md "Crowds" has the table; scripts/crowd_bound.py says how
# many of these cases any planner on the straight line could win from what it sees.
name: crowds_fov
description: "crowds, MCSB with a 180 and a 360 degree sensor"
scenarios:
  - {files: "../scenarios/crowds/eth_*.yaml", family: crowd}
  - {files: "../scenarios/crowds/hotel_*.yaml", family: crowd}
  - {files: "../scenarios/crowds/synthetic_*.yaml", family: crowd_synthetic}
variants:
  - {name: fov_180}
  - {name: fov_360, sensor: {fov_deg: 360}}
planners: [mcsb, straight, still]
seeds: [1]
