# Made by scripts/make_crowd_scenes.py: ETH BIWI "eth" (Pellegrini et al. 2009)
# replayed over a walled 10 x 10 m arena; recording window
# [1, -3, 11, 7] from t = 280 s; the robot crosses left. Measured: 2.60 pedestrians in the arena on average
# over the first 70 s.
name: eth_17
description: "eth pedestrians, window from 280 s, crossing left, 2.6 in the arena on average"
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
      time_offset: 280
      translate: [-1, 3]
      region: [1, -3, 11, 7]
      max_pedestrians: 140
      entry_margin: 1
task:
  start: {x: 9.5, y: 5, heading_deg: 180}
  goal: [0.5, 5]
planner:
  type: mcsb
sim:
  max_time: 150
  seed: 1
