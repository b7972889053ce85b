# A living room; the prototype run's start (1, 1), its goal (2.5, 3.5) and the straight line
# between them stay clear by more than the robot's size.
# Written by scripts/make-maps.py; docs/maps.md describes the format and the maps.
image: room.pgm
mode: trinary
resolution: 0.05
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
