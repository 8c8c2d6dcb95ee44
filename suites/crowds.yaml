# The crowd benchmark (issue 11; docs/benchmarks.md, "Crowds"): the default robot crosses a
# 10 m arena through pedestrians. 60 windows of the real ETH BIWI recordings (30 "eth",
# 30 "hotel", family crowd) and 36 seeded synthetic crowds (straight-line and social-force
# paths, family crowd_synthetic), all made by scripts/make_crowd_scenes.py into
# scenarios/crowds/. Every planner, plus the calibration baselines: `straight` (blind) says
# what driving through gives, and a scene where `still` (never moves) is hit cannot be won by
# waiting: the summary reports success over the other scenes too ("avoidable").
# Needs the data folder (CENTIBUG_DATA or --data-dir) for the recorded crowds.
name: crowds
description: "60 recorded + 36 synthetic crowd crossings, every planner and straight/still"
scenarios:
  - {files: "../scenarios/crowds/eth_*.yaml", family: crowd}
  - {files: "../scenarios/crowds/hotel_*.yaml", family: crowd}
  - {files: "../scenarios/crowds/synthetic_*.yaml", family: crowd_synthetic}
planners: [all, straight, still]
seeds: [1]
