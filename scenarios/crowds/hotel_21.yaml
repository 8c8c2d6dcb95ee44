# Made by scripts/make_crowd_scenes.py: ETH BIWI "hotel" (Pellegrini et al. 2009)
# replayed over a walled 7 x 10 m arena; recording window
# [-4, -8, 3, 2] from t = 380 s; the robot crosses right. Measured: 3.26 pedestrians in the arena on average
# over the first 70 s.
name: hotel_21
description: "hotel pedestrians, window from 380 s, crossing right, 3.3 in the arena on average"
world:
  obstacles:
    - {type: rectangle, center: [3.5, -0.05], size: [7.2, 0.1]}
    - {type: rectangle, center: [3.5, 10.05], size: [7.2, 0.1]}
    - {type: rectangle, center: [-0.05, 5], size: [0.1, 10.2]}
    - {type: rectangle, center: [7.05, 5], size: [0.1, 10.2]}
  crowds:
    - type: eth
      file: data:pedestrians/biwi_hotel.txt
      radius: 0.25
      time_offset: 380
      translate: [4, 8]
      region: [-4, -8, 3, 2]
      max_pedestrians: 66
      entry_margin: 1
task:
  start: {x: 0.5, y: 5, heading_deg: 0}
  goal: [6.5, 5]
planner:
  type: mcsb
sim:
  max_time: 150
  seed: 1
