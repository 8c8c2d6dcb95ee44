# Malformed on purpose: the map file does not exist (line 5).
world:
  maps:
    - type: movingai
      file: maps/does_not_exist.map
      cell_size: 0.2
task:
  start: {x: 0.5, y: 0.5}
  goal: [4, 4]
