# Shelves in eight rows running north, with aisles of 0.50 m between them, barely wider than
# two DiddyBorgs side by side; a cross aisle of 0.60 m through the middle, 0.50 m along the
# top wall, and an open loading area along the bottom and the left (the start (1, 1)).
# Written by scripts/make-maps.py; docs/maps.md describes the format and the maps.
image: warehouse.pgm
mode: trinary
resolution: 0.05
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
