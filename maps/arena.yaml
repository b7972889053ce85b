# The thesis's arena: empty, walls at its border.
# Written by scripts/make-maps.py; docs/maps.md describes the format and the maps.
image: arena.pgm
mode: trinary
resolution: 0.05
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
