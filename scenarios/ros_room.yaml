# A ROS map_server map (map.yaml + map.pgm): the turtlebot3 world, a 5.6 x 5.2 m arena with
# nine pillars, at 0.05 m per cell (maps/turtlebot3_world.yaml, a cropped copy of
# ../shared/data/rosmaps/turtlebot3; see maps/README.md). Cells the map calls unknown count
# as occupied, so the arena is closed. The straight line from start to goal runs into the
# three middle pillars.
name: ros_room
description: "ROS map_server map (turtlebot3 world): across the arena past the middle pillars"
world:
  maps:
    - {type: ros, file: maps/turtlebot3_world.yaml, unknown_is_occupied: true}
task:
  start: {x: -2.0, y: 0.0, heading_deg: 0}
  goal: [2.1, 0.0]
planner:
  type: mcsb
sim:
  max_time: 600
  seed: 1
