# ROS map_server map of the turtlebot3 world (ROBOTIS turtlebot3, Apache-2.0), cropped to
# the arena: see README.md in this folder. Same world coordinates as the original.
image: turtlebot3_world.pgm
resolution: 0.050000
origin: [-3.150000, -2.800000, 0.000000]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
