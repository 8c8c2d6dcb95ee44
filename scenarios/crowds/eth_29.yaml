# Made by scripts/make_crowd_scenes.py: ETH BIWI "eth" (Pellegrini et al. 2009)
# replayed over a walled 10 x 10 m arena; recording window
# [3, 3, 13, 13] from t = 360 s; the robot crosses right. Measured: 5.27 pedestrians in the arena on average
# over the first 70 s.
name: eth_29
description: "eth pedestrians, window from 360 s, crossing right, 5.3 in the arena on average"
world:
  obstacles:
    - {type: rectangle, center: [5, -0.05], size: [10.2, 0.1]}
    - {type: rectangle, center: [5, 10.05], size: [10.2, 0.1]}
    - {type: rectangle, center: [-0.05, 5], size: [0.1, 10.2]}
    - {type: rectangle, center: [10.05, 5], size: [0.1, 10.2]}
  crowds:
    - type: eth
      file: data:pedestrians/biwi_eth.txt
      radius: 0.25
      time_offset: 360
      translate: [-3, -3]
      region: [3, 3, 13, 13]
      max_pedestrians: 106
      entry_margin: 1
task:
  start: {x: 0.5, y: 5, heading_deg: 0}
  goal: [9.5, 5]
planner:
  type: mcsb
sim:
  max_time: 150
  seed: 1
