# Peak memory over a long bench (issue 5, scripts/bench_throughput.sh): 10,000 runs of two
# small scenes (1,000 seeds x 5 planners x 2 scenes). Memory must stay flat: nothing kept per
# run beyond its CSV row.
name: memory
description: "10,000 short runs: memory must not grow per run"
scenarios:
  - ../scenarios/open_field.yaml
  - ../scenarios/wide_gap.yaml
planners: [mcsb, bug2, tangentbug, pointbug, csb]
seeds: {first: 1, count: 1000}
limits: {max_time_s: 60}
