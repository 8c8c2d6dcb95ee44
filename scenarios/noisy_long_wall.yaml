# long_wall.yaml with a noisy range sensor: every range return gets Gaussian noise of
# 0.005 m standard deviation, drawn from sim.seed. So here, unlike the noise-free scenes,
# `centibug run --seed N` changes the trace (and its trace_hash), not only the seed field.
name: noisy_long_wall
description: "long_wall with 0.005 m Gaussian range noise: --seed changes the run"
world:
  obstacles:
    - {type: rectangle, center: [2.5, 2.5], size: [3.0, 0.1], heading_deg: 0}
sensor:
  noise_stddev: 0.005
task:
  start: {x: 2.5, y: 0.5, heading_deg: 90}
  goal: [2.5, 4.5]
planner:
  type: mcsb
sim:
  max_time: 600
  seed: 1
