# Exact swept tests (issue 10): a crowd (ETH BIWI format, graze_crowd.txt: frame id x y at
# 25 fps, a sample every 10 frames) of five pedestrians, discs of radius 0.1 m, zigzagging
# past the straight route of the default chain as in graze_track.yaml, at 1, 5, 10, 20 and
# 40 mm from the bodies' top side (y = 0.03) at their lowest samples. Pedestrian 99 stands
# far away over frames 0-10 so that the file's first frame is t = 0. Driven straight (+x) by
# the test; no contact is real.
name: graze_crowd
description: "a crowd passing a chain at 1-40 mm"
world:
  crowds:
    - {type: eth, file: graze_crowd.txt, radius: 0.1}
task:
  start: {x: 0.0, y: 0.0, heading_deg: 0}
  goal: [4.5, 0.0]
planner:
  type: mcsb
sim:
  max_time: 30
