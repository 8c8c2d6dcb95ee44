# Made by scripts/make_crowd_scenes.py: ETH BIWI "hotel" (Pellegrini et al. 2009)
# replayed over a walled 7 x 10 m arena; recording window
# [-3, -7, 4, 3] from t = 420 s; the robot crosses down. Measured: 2.40 pedestrians in the arena on average
# over the first 70 s.
name: hotel_16
description: "hotel pedestrians, window from 420 s, crossing down, 2.4 in the arena on average"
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
      time_offset: 420
      translate: [3, 7]
      region: [-3, -7, 4, 3]
      max_pedestrians: 62
      entry_margin: 1
task:
  start: {x: 3.5, y: 9.5, heading_deg: -90}
  goal: [3.5, 0.5]
planner:
  type: mcsb
sim:
  max_time: 150
  seed: 1
