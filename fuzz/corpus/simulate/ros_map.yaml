name: ros_map
world:
  maps:
    - {type: ros, file: data:rosmaps/synthetic/map.yaml, unknown_is_occupied: true}
    - {type: movingai, file: "data:movingai/maps/empty-8-8.map", cell_size: 0.1, origin: [3, 3]}
task:
  start: {x: 0.0, y: -0.5, heading_deg: 0}
  goal: [0.4, 0.4]
  goal_tolerance: 0.1
