# Made by scripts/make_crowd_scenes.py: ETH BIWI "hotel" (Pellegrini et al. 2009)
# replayed over a walled 7 x 10 m arena; recording window
# [-3, -6, 4, 4] from t = 180 s; the robot crosses left. Measured: 0.85 pedestrians in the arena on average
# over the first 70 s.
name: hotel_03
description: "hotel pedestrians, window from 180 s, crossing left, 0.9 in the arena on average"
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
      time_offset: 180
      translate: [3, 6]
      region: [-3, -6, 4, 4]
      max_pedestrians: 28
      entry_margin: 1
task:
  start: {x: 6.5, y: 5, heading_deg: 180}
  goal: [0.5, 5]
planner:
  type: mcsb
sim:
  max_time: 150
  seed: 1
