# Real pedestrians (ETH BIWI "eth" sequence, Pellegrini et al. 2009) replayed open-loop as
# discs of radius 0.25 m over an open 10 x 10 m walled arena; the robot crosses the crowd.
# Choice of the window: in the recording (x -7.7 .. 14.4 m, y -3.2 .. 13.2 m) people walk
# mostly along x (mean |dx| 12.5 m per track against 2.1 m in y), densest in the band
# y = 2 .. 8 m. The region [0, 0, 10, 10] of the recording is laid 1:1 on the arena
# (translate [0, 0], no rotation), so the flow runs left-right across the robot's
# bottom-to-top route x = 5 (the band is crossed between t ~ 7.5 s and ~ 37.5 s of a
# straight run at 0.2 m/s). The crowd is bursty (groups), so the window was chosen by
# measuring: time_offset 260 s with the first 60 pedestrians that enter the region from
# then on keeps on average 3 (up to 12) of them inside the arena over the first 70 s,
# never none for more than 4.4 s, and none near the start at t = 0.
name: crowd_eth
description: "ETH pedestrians cross a 10 x 10 m arena; the robot goes through the crowd"
world:
  obstacles:
    - {type: rectangle, center: [5.0, -0.05], size: [10.2, 0.1]}
    - {type: rectangle, center: [5.0, 10.05], size: [10.2, 0.1]}
    - {type: rectangle, center: [-0.05, 5.0], size: [0.1, 10.2]}
    - {type: rectangle, center: [10.05, 5.0], size: [0.1, 10.2]}
  crowds:
    - type: eth
      file: data:pedestrians/biwi_eth.txt
      radius: 0.25
      time_offset: 260
      translate: [0, 0]
      rotate_deg: 0
      region: [0, 0, 10, 10]
      max_pedestrians: 60
task:
  start: {x: 5.0, y: 0.5, heading_deg: 90}
  goal: [5.0, 9.5]
planner:
  type: mcsb
sim:
  max_time: 110
  seed: 1
