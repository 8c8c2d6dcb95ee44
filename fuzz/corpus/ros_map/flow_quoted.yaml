image: "map.pgm"
resolution: 5e-2
origin: [0, 0, 0]
negate: 1
occupied_thresh: 1
free_thresh: 0
mode: trinary
