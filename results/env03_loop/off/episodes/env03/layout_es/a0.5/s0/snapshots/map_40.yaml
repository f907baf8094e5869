image: map_40.pgm
resolution: 0.10000000149011612
origin: [-10.4, -6.1000000000000005, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
