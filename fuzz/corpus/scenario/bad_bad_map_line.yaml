# Malformed on purpose: bad_map_line.map has a short row (that file's line 7).
world:
  maps:
    - {type: movingai, file: bad_map_line.map, cell_size: 0.5}
task:
  start: {x: -1, y: -1}
  goal: [-2, -2]
