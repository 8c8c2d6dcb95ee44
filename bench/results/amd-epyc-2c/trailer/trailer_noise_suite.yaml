# MCSB under trailer kinematics with noise (range, dropout, odometry drift), seeds 1-2; run with
#   bash scripts/judge-suite.sh bench/results/amd-epyc-2c/trailer/trailer_noise_suite.yaml --out OUT --no-plots
name: trailer_noise
scenarios:
  - ../../../../scenarios/[a-df-z]*.yaml
  - ../../../../scenarios/enclosed_goal.yaml
planners: [mcsb]
seeds: [1, 2]
variants:
  - {name: trailer, robot: {kinematics: trailer}}
  - {name: trailer_range_0.01, robot: {kinematics: trailer}, sensor: {noise_stddev: 0.01}}
  - {name: trailer_dropout_0.05, robot: {kinematics: trailer}, sensor: {dropout: 0.05}}
  - {name: trailer_odometry_0.02, robot: {kinematics: trailer, odometry: {per_metre: 0.02}}}
