#!/usr/bin/env python3
"""Writes the shipped maps, maps/*.yaml and maps/*.pgm, in the ROS map_server convention, and
the warehouse's lane graph, maps/warehouse.lanes.toml (docs/traffic.md).

    scripts/make-maps.py [OUTPUT_FOLDER]    (default: the repository's maps/)

Each map is 10 m x 10 m at 0.05 m a pixel (200 x 200), its origin at (0, 0): the simulator's
arena, x and y in [0, 10]. Pixels are 0 (occupied) or 254 (free), as map_saver writes them;
walls are 0.10 m thick at the border. Every shape is given in metres on the 0.05 m grid, so
it covers whole pixels. The output depends on nothing but this file: running it again writes
the same bytes (docs/maps.md says what each map is for).
"""
import os
import sys
import textwrap

RESOLUTION = 0.05
SIZE_M = 10.0
PIXELS = round(SIZE_M / RESOLUTION)
FREE = 254
OCCUPIED = 0
WALL_M = 0.10

# The DiddyBorg's footprint (0.24 m long, 0.20 m wide): two side by side need 0.40 m.
WAREHOUSE_AISLE_M = 0.50
WAREHOUSE_SHELF_M = 0.40


class Map:
    def __init__(self):
        self.rows = [bytearray([FREE]) * PIXELS for _ in range(PIXELS)]

    def box(self, x0, y0, x1, y1):
        """Occupies the rectangle from (x0, y0) to (x1, y1), metres; row 0 is the top (y = 10)."""
        first_column, last_column = round(x0 / RESOLUTION), round(x1 / RESOLUTION)
        first_row, last_row = PIXELS - round(y1 / RESOLUTION), PIXELS - round(y0 / RESOLUTION)
        for row in range(first_row, last_row):
            for column in range(first_column, last_column):
                self.rows[row][column] = OCCUPIED

    def border(self):
        self.box(0.0, 0.0, SIZE_M, WALL_M)
        self.box(0.0, SIZE_M - WALL_M, SIZE_M, SIZE_M)
        self.box(0.0, 0.0, WALL_M, SIZE_M)
        self.box(SIZE_M - WALL_M, 0.0, SIZE_M, SIZE_M)

    def pgm(self):
        return b"P5\n%d %d\n255\n" % (PIXELS, PIXELS) + b"".join(bytes(row) for row in self.rows)


def arena():
    """The thesis's arena: empty, walls at its border."""
    world = Map()
    world.border()
    return world


def room():
    """A living room; the prototype run's start (1, 1), its goal (2.5, 3.5) and the straight
    line between them stay clear by more than the robot's size."""
    world = Map()
    world.border()
    world.box(1.0, 9.0, 3.0, 9.9)     # a sofa against the top wall
    world.box(1.5, 7.8, 2.5, 8.4)     # the coffee table in front of it
    world.box(3.5, 8.8, 4.3, 9.6)     # an armchair
    world.box(0.1, 4.5, 0.55, 6.5)    # a sideboard along the left wall
    world.box(5.0, 4.6, 6.6, 5.5)     # the dining table
    for x in (5.2, 5.95):             # its four chairs, two a side
        world.box(x, 4.0, x + 0.45, 4.45)
        world.box(x, 5.65, x + 0.45, 6.1)
    world.box(9.5, 2.0, 9.9, 6.0)     # a shelf along the right wall
    world.box(7.5, 0.1, 9.0, 0.8)     # a desk against the bottom wall
    world.box(8.0, 0.95, 8.45, 1.4)   # and its chair
    world.box(4.0, 1.8, 4.3, 2.1)     # a plant pot
    return world


def warehouse():
    """Shelves in eight rows running north, with aisles of 0.50 m between them, barely wider
    than two DiddyBorgs side by side; a cross aisle of 0.60 m through the middle, 0.50 m along
    the top wall, and an open loading area along the bottom and the left (the start (1, 1))."""
    world = Map()
    world.border()
    shelves = 8
    first_x = SIZE_M - WALL_M - shelves * (WAREHOUSE_SHELF_M + WAREHOUSE_AISLE_M)  # the last aisle ends at the wall
    bottom, cross_low, cross_high, top = 2.0, 5.5, 6.1, SIZE_M - WALL_M - WAREHOUSE_AISLE_M
    for k in range(shelves):
        x = round(first_x + k * (WAREHOUSE_SHELF_M + WAREHOUSE_AISLE_M), 2)
        world.box(x, bottom, x + WAREHOUSE_SHELF_M, cross_low)
        world.box(x, cross_high, x + WAREHOUSE_SHELF_M, top)
    world.box(5.0, 0.6, 6.2, 1.4)     # two pallets in the loading area
    world.box(7.5, 0.6, 8.7, 1.4)
    return world


def warehouse_aisles():
    """The x of each aisle's centre, west to east: the lane graph's aisles."""
    shelves = 8
    first_x = SIZE_M - WALL_M - shelves * (WAREHOUSE_SHELF_M + WAREHOUSE_AISLE_M)
    return [round(first_x + k * (WAREHOUSE_SHELF_M + WAREHOUSE_AISLE_M) + WAREHOUSE_SHELF_M + WAREHOUSE_AISLE_M / 2, 2)
            for k in range(shelves)]


def warehouse_lanes():
    """The warehouse's one-way lanes, as a TOML drawing: aisles alternately north and south,
    the cross aisle west, the top aisle east, a road east under the shelves and one west along
    the bottom wall, a lane north along the west wall with six drive-through bays (chargers in the first two), a link
    from it onto the road, and a lane from the cross aisle south onto the road. The shortest
    loop is round two aisles (docs/traffic.md: why no robot deadlocks). Every lane keeps the robot's centre 0.25 m or more from a
    wall or a shelf, more than the costmap's lethal 0.181 m."""
    aisles = warehouse_aisles()
    road, bottom, cross, top = 1.70, 0.35, 5.80, 9.65
    west_up, west_down = 0.60, 2.10
    bays = [1.00, 2.40, 3.80, 5.20, 6.60, 8.00]  # where each bay's pocket leaves the west lane
    lanes, places = [], []

    def lane(name, points):
        lanes.append((name, points))

    low, high = 3.75, 7.75  # the shelves' stations, halfway along each aisle's two halves
    for k, x in enumerate(aisles):
        points = [(x, road), (x, low), (x, cross), (x, high), (x, top)]
        if k % 2 == 1:
            points.reverse()  # south
        if k == len(aisles) - 1:
            points.append((x, bottom))  # the east aisle runs on down to the bottom road
        lane(f"aisle-{k + 1}", points)
        places.append((f"shelf-{k + 1}-low", "station", (x, low)))
        places.append((f"shelf-{k + 1}-high", "station", (x, high)))
    lane("top", [(west_up, top)] + [(x, top) for x in aisles])
    lane("cross", [(x, cross) for x in reversed(aisles)] + [(west_down, cross)])
    lane("road", [(west_down, road)] + [(x, road) for x in aisles])
    docks = (7.00, 4.25)
    lane("bottom", [(aisles[-1], bottom)] + [(x, bottom) for x in docks] + [(west_up, bottom)])
    lane("west-down", [(west_down, cross), (west_down, road)])  # onto the road east
    up = [(west_up, bottom)]
    for y in bays:
        up += [(west_up, y), (west_up, round(y + 0.9, 2))]
    lane("west-up", up + [(west_up, top)])
    lane("link", [(west_up, bays[1]), (west_down, road)])  # from the bays onto the road east
    for n, y in enumerate(bays):
        pocket = (round(west_up + 0.75, 2), round(y + 0.45, 2))
        lane(f"bay-{n + 1}", [(west_up, y), pocket, (west_up, round(y + 0.9, 2))])
        # The first two bays have chargers (docs/tasks.md): traffic parks idle robots in the others.
        places.append((f"bay-{n + 1}", "charger" if n < 2 else "parking", pocket))
    for n, x in enumerate(reversed(docks)):
        places.append((f"dock-{n + 1}", "station", (x, bottom)))

    def point(p):
        return f"[{p[0]:.2f}, {p[1]:.2f}]"

    text = ["# " + line for line in textwrap.wrap(" ".join(warehouse_lanes.__doc__.split()), 92)]
    text += ["# Written by scripts/make-maps.py; docs/traffic.md describes the format.",
             'map = "warehouse.yaml"', "spacing_m = 0.45", "separation_m = 0.45", ""]
    for name, points in lanes:
        text += ["[[lanes]]", f'name = "{name}"', "points = [" + ", ".join(point(p) for p in points) + "]", ""]
    for name, kind, at in places:
        text += ["[[places]]", f'name = "{name}"', f'kind = "{kind}"', f"at = {point(at)}", ""]
    return "\n".join(text)


YAML = """{title}
# Written by scripts/make-maps.py; docs/maps.md describes the format and the maps.
image: {name}.pgm
mode: trinary
resolution: {resolution}
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
"""


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    output = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "maps")
    os.makedirs(output, exist_ok=True)
    for name, make in (("arena", arena), ("room", room), ("warehouse", warehouse)):
        title = textwrap.fill(" ".join(make.__doc__.split()), 92, initial_indent="# ", subsequent_indent="# ")
        with open(os.path.join(output, name + ".pgm"), "wb") as image:
            image.write(make().pgm())
        with open(os.path.join(output, name + ".yaml"), "w", newline="\n") as description:
            description.write(YAML.format(title=title, name=name, resolution=RESOLUTION))
    with open(os.path.join(output, "warehouse.lanes.toml"), "w", newline="\n") as lanes:
        lanes.write(warehouse_lanes())


if __name__ == "__main__":
    main()
