# Every canonical scene x every planner, once as shipped (follow_the_leader) and once with
# passive trailers (issue 10, item 5). Run from the repository root:
#   bash scripts/judge-suite.sh bench/results/amd-epyc-2c/trailer/canonical_trailer_suite.yaml \
#     --out OUT --no-plots
name: canonical_trailer
description: "canonical scenes x every planner, follow_the_leader and trailer kinematics"
scenarios:
  - ../../../../scenarios/*.yaml
planners: all
seeds: [1]
variants:
  - {name: follow_the_leader}
  - {name: trailer, robot: {kinematics: trailer}}
