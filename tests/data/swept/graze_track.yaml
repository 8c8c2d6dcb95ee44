# Exact swept tests (issue 10): recorded-track obstacles zigzag past the straight route of
# the default chain (bodies' top side at y = 0.03), against its direction at 0.25 m/s along
# x, a sample every 0.4 s, alternately 0.05 m nearer and farther: the heading jumps at every
# sample. Discs of radius 0.1 m pass at 1, 5, 10, 20 and 40 mm (the lowest samples), then a
# 0.2 x 0.1 box at 10 mm. Driven straight (+x) by the test; no contact is real.
name: graze_track
description: "zigzag tracks passing a chain at 1-40 mm"
world:
  moving:
    # gap 1 mm: lowest samples at y = 0.03 + 0.001 + 0.1, passing the chain at t ~ 3 s
    - shape: {type: circle, radius: 0.1}
      motion:
        type: track
        samples: [[0.6, 1.0375, 0.131000], [1.0, 0.9375, 0.181000], [1.4, 0.8375, 0.131000], [1.8, 0.7375, 0.181000], [2.2, 0.6375, 0.131000], [2.6, 0.5375, 0.181000], [3.0, 0.4375, 0.131000], [3.4, 0.3375, 0.181000], [3.8, 0.2375, 0.131000], [4.2, 0.1375, 0.181000], [4.6, 0.0375, 0.131000], [5.0, -0.0625, 0.181000], [5.4, -0.1625, 0.131000]]
    # gap 5 mm: lowest samples at y = 0.03 + 0.005 + 0.1, passing the chain at t ~ 6 s
    - shape: {type: circle, radius: 0.1}
      motion:
        type: track
        samples: [[3.6, 1.6375, 0.135000], [4.0, 1.5375, 0.185000], [4.4, 1.4375, 0.135000], [4.8, 1.3375, 0.185000], [5.2, 1.2375, 0.135000], [5.6, 1.1375, 0.185000], [6.0, 1.0375, 0.135000], [6.4, 0.9375, 0.185000], [6.8, 0.8375, 0.135000], [7.2, 0.7375, 0.185000], [7.6, 0.6375, 0.135000], [8.0, 0.5375, 0.185000], [8.4, 0.4375, 0.135000]]
    # gap 10 mm: lowest samples at y = 0.03 + 0.01 + 0.1, passing the chain at t ~ 9 s
    - shape: {type: circle, radius: 0.1}
      motion:
        type: track
        samples: [[6.6, 2.2375, 0.140000], [7.0, 2.1375, 0.190000], [7.4, 2.0375, 0.140000], [7.8, 1.9375, 0.190000], [8.2, 1.8375, 0.140000], [8.6, 1.7375, 0.190000], [9.0, 1.6375, 0.140000], [9.4, 1.5375, 0.190000], [9.8, 1.4375, 0.140000], [10.2, 1.3375, 0.190000], [10.6, 1.2375, 0.140000], [11.0, 1.1375, 0.190000], [11.4, 1.0375, 0.140000]]
    # gap 20 mm: lowest samples at y = 0.03 + 0.02 + 0.1, passing the chain at t ~ 12 s
    - shape: {type: circle, radius: 0.1}
      motion:
        type: track
        samples: [[9.6, 2.8375, 0.150000], [10.0, 2.7375, 0.200000], [10.4, 2.6375, 0.150000], [10.8, 2.5375, 0.200000], [11.2, 2.4375, 0.150000], [11.6, 2.3375, 0.200000], [12.0, 2.2375, 0.150000], [12.4, 2.1375, 0.200000], [12.8, 2.0375, 0.150000], [13.2, 1.9375, 0.200000], [13.6, 1.8375, 0.150000], [14.0, 1.7375, 0.200000], [14.4, 1.6375, 0.150000]]
    # gap 40 mm: lowest samples at y = 0.03 + 0.04 + 0.1, passing the chain at t ~ 15 s
    - shape: {type: circle, radius: 0.1}
      motion:
        type: track
        samples: [[12.6, 3.4375, 0.170000], [13.0, 3.3375, 0.220000], [13.4, 3.2375, 0.170000], [13.8, 3.1375, 0.220000], [14.2, 3.0375, 0.170000], [14.6, 2.9375, 0.220000], [15.0, 2.8375, 0.170000], [15.4, 2.7375, 0.220000], [15.8, 2.6375, 0.170000], [16.2, 2.5375, 0.220000], [16.6, 2.4375, 0.170000], [17.0, 2.3375, 0.220000], [17.4, 2.2375, 0.170000]]
    # a 0.2 x 0.1 box on a zigzag: its heading jumps by 2 atan(0.5) at every sample; its lowest
    # corner is 0.1 sin(atan 0.5) + 0.05 cos(atan 0.5) = 0.089443 below its centre, so 10 mm
    - shape: {type: rectangle, size: [0.2, 0.1]}
      motion:
        type: track
        samples: [[15.6, 4.0375, 0.129443], [16.0, 3.9375, 0.179443], [16.4, 3.8375, 0.129443], [16.8, 3.7375, 0.179443], [17.2, 3.6375, 0.129443], [17.6, 3.5375, 0.179443], [18.0, 3.4375, 0.129443], [18.4, 3.3375, 0.179443], [18.8, 3.2375, 0.129443], [19.2, 3.1375, 0.179443], [19.6, 3.0375, 0.129443], [20.0, 2.9375, 0.179443], [20.4, 2.8375, 0.129443]]
task:
  start: {x: 0.0, y: 0.0, heading_deg: 0}
  goal: [4.5, 0.0]
planner:
  type: mcsb
sim:
  max_time: 30
