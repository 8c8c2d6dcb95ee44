# Made by scripts/make_crowd_scenes.py: ETH BIWI "eth" (Pellegrini et al. 2009)
# replayed over a walled 10 x 10 m arena; recording window
# [-3, -3, 7, 7] from t = 20 s; the robot crosses up. Measured: 0.95 pedestrians in the arena on average
# over the first 70 s.
name: eth_04
description: "eth pedestrians, window from 20 s, crossing up, 0.9 in the arena on average"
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
      time_offset: 20
      translate: [3, 3]
      region: [-3, -3, 7, 7]
      max_pedestrians: 55
      entry_margin: 1
task:
  start: {x: 5, y: 0.5, heading_deg: 90}
  goal: [5, 9.5]
planner:
  type: mcsb
sim:
  max_time: 150
  seed: 1
