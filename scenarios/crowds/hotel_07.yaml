# Made by scripts/make_crowd_scenes.py: ETH BIWI "hotel" (Pellegrini et al. 2009)
# replayed over a walled 7 x 10 m arena; recording window
# [-4, -11, 3, -1] from t = 480 s; the robot crosses left. Measured: 1.24 pedestrians in the arena on average
# over the first 70 s.
name: hotel_07
description: "hotel pedestrians, window from 480 s, crossing left, 1.2 in the arena on average"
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
      time_offset: 480
      translate: [4, 11]
      region: [-4, -11, 3, -1]
      max_pedestrians: 35
      entry_margin: 1
task:
  start: {x: 6.5, y: 5, heading_deg: 180}
  goal: [0.5, 5]
planner:
  type: mcsb
sim:
  max_time: 150
  seed: 1
