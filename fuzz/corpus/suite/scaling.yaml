# Throughput and --jobs scaling (issue 5, scripts/bench_throughput.sh): the static canonical
# scenes with every planner and four seeds, short enough to repeat.
name: scaling
description: "static canonical scenes x every planner x 4 seeds"
scenarios:
  - ../scenarios/open_field.yaml
  - ../scenarios/long_wall.yaml
  - ../scenarios/u_trap.yaml
  - ../scenarios/wide_gap.yaml
  - ../scenarios/narrow_gap.yaml
  - ../scenarios/static_field.yaml
planners: all
seeds: [1, 2, 3, 4]
limits: {max_time_s: 120}
