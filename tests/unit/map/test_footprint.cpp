#include "footprint.hpp"

#include "map_error.hpp"

#include <catch2/catch.hpp>

#include <algorithm>

using namespace diddy::map;
using Catch::Matchers::Contains;

namespace {

// 10 x 10 cells of 0.1 m from (0, 0), free but for the cell (7, 2): x 0.7..0.8, y 0.7..0.8.
OccupancyGrid grid_with_a_wall() {
    std::vector<std::int8_t> values(100, kFreeValue);
    values[2 * 10 + 7] = kOccupiedValue;
    return OccupancyGrid(10, 10, 0.1, {0.0, 0.0}, values, "walls.pgm");
}

const Footprint kDiddyBorg{0.24, 0.20};

bool covers(const std::vector<Cell>& cells, Cell cell) { return std::find(cells.begin(), cells.end(), cell) != cells.end(); }

}  // namespace

TEST_CASE("footprint: an axis-aligned rectangle covers the cells it overlaps, not those it touches") {
    const OccupancyGrid grid = grid_with_a_wall();
    // 0.2 x 0.2 centred on a cell corner (0.5, 0.5): exactly the four cells x 0.4..0.6, y 0.4..0.6.
    const std::vector<Cell> cells = cells_under(grid, {0.2, 0.2}, {0.5, 0.5, 90.0});
    CHECK(cells == std::vector<Cell>{{4, 4}, {5, 4}, {4, 5}, {5, 5}});
}

TEST_CASE("footprint: the length lies along the heading") {
    const OccupancyGrid grid = grid_with_a_wall();
    const Pose east{0.55, 0.55, 90.0};
    const Pose north{0.55, 0.55, 0.0};
    // 0.24 long: from the centre of cell (5, 4) it reaches 0.12 each way, into the neighbours.
    CHECK(cells_under(grid, {0.24, 0.02}, east) == std::vector<Cell>{{4, 4}, {5, 4}, {6, 4}});
    CHECK(cells_under(grid, {0.24, 0.02}, north) == std::vector<Cell>{{5, 3}, {5, 4}, {5, 5}});
}

TEST_CASE("footprint: a turned rectangle reaches its corners' cells, not its bounding box's") {
    const OccupancyGrid grid = grid_with_a_wall();
    // A thin 0.4 m bar facing north-east through the centre of cell (5, 4): the cells of its
    // diagonal, and none of the bounding box's far corners.
    const std::vector<Cell> cells = cells_under(grid, {0.4, 0.01}, {0.55, 0.55, 45.0});
    CHECK(covers(cells, {5, 4}));
    CHECK(covers(cells, {6, 3}));
    CHECK(covers(cells, {4, 5}));
    CHECK_FALSE(covers(cells, {4, 3}));
    CHECK_FALSE(covers(cells, {6, 5}));
}

TEST_CASE("footprint: where_blocked finds the wall under the robot") {
    const OccupancyGrid grid = grid_with_a_wall();
    CHECK_FALSE(where_blocked(grid, kDiddyBorg, {0.3, 0.3, 90.0}));
    // Its front edge at x 0.72 overlaps the wall's cell (x 0.7..0.8, y 0.7..0.8).
    const auto blocked = where_blocked(grid, kDiddyBorg, {0.6, 0.75, 90.0});
    REQUIRE(blocked);
    CHECK(blocked->cell == Cell{7, 2});
    CHECK(blocked->occupancy == Occupancy::occupied);
    CHECK(blocked->center.x == Approx(0.75));
    CHECK(blocked->center.y == Approx(0.75));
    // Flush against it (front edge at x 0.70 exactly): a touch, not a contact.
    CHECK_FALSE(where_blocked(grid, kDiddyBorg, {0.58, 0.75, 90.0}));
}

TEST_CASE("footprint: unknown cells do not block, the map's edge does") {
    std::vector<std::int8_t> values(100, kUnknownValue);
    const OccupancyGrid unknown(10, 10, 0.1, {0.0, 0.0}, values);
    CHECK_FALSE(where_blocked(unknown, kDiddyBorg, {0.5, 0.5, 90.0}));
    const auto blocked = where_blocked(unknown, kDiddyBorg, {0.05, 0.5, 90.0});
    REQUIRE(blocked);
    CHECK(blocked->occupancy == Occupancy::outside);
    CHECK(blocked->cell.column == -1);
}

TEST_CASE("footprint: a start pose inside a wall is refused with the pixel, the file and the fix") {
    const OccupancyGrid grid = grid_with_a_wall();
    CHECK_NOTHROW(check_start_pose(grid, kDiddyBorg, {0.3, 0.3, 90.0}));
    CHECK_THROWS_AS(check_start_pose(grid, kDiddyBorg, {0.75, 0.75, 90.0}), MapError);
    CHECK_THROWS_WITH(check_start_pose(grid, kDiddyBorg, {0.75, 0.75, 90.0}),
                      "start pose (0.75, 0.75) is inside a wall at pixel (7, 2) of walls.pgm (the cell at x, y "
                      "(0.75, 0.75)): move start_x/start_y or edit the map");
}

TEST_CASE("footprint: a start pose beyond the map's edge is refused with the map's extent") {
    const OccupancyGrid grid = grid_with_a_wall();
    CHECK_THROWS_WITH(check_start_pose(grid, kDiddyBorg, {1.5, 0.5, 90.0}),
                      "start pose (1.50, 0.50) puts the robot beyond the edge of walls.pgm, which spans x 0.00 to "
                      "1.00 and y 0.00 to 1.00: move start_x/start_y or use a larger map");
}

TEST_CASE("footprint: turning in place, its corners reach half the diagonal from the centre") {
    CHECK(diddy::map::Footprint{0.24, 0.20}.turning_reach_m() == Approx(0.15620).margin(1e-5));
    CHECK(diddy::map::Footprint{0.30, 0.40}.turning_reach_m() == Approx(0.25));
}

TEST_CASE("footprint: two robots overlap when their rectangles share area, not when they only touch") {
    const diddy::map::Footprint footprint{0.24, 0.20};
    using diddy::map::footprints_overlap;
    // Both facing north: side by side, 0.20 m apart centre to centre, they touch along a side.
    CHECK_FALSE(footprints_overlap(footprint, {1.0, 1.0, 0.0}, {1.20, 1.0, 0.0}));
    CHECK(footprints_overlap(footprint, {1.0, 1.0, 0.0}, {1.19, 1.0, 0.0}));
    // Nose to tail: 0.24 m touches, 0.23 m overlaps.
    CHECK_FALSE(footprints_overlap(footprint, {1.0, 1.0, 0.0}, {1.0, 1.24, 0.0}));
    CHECK(footprints_overlap(footprint, {1.0, 1.0, 0.0}, {1.0, 1.23, 0.0}));
    // One turned by 45 degrees beside the other: its corner reaches 0.156 m, so at 0.25 m
    // centre to centre (0.10 m + 0.156 m > 0.25 m) they overlap, at 0.26 m they do not.
    CHECK(footprints_overlap(footprint, {1.0, 1.0, 0.0}, {1.25, 1.0, 45.0}));
    CHECK_FALSE(footprints_overlap(footprint, {1.0, 1.0, 0.0}, {1.26, 1.0, 45.0}));
    // Symmetric, and far apart is apart.
    CHECK(footprints_overlap(footprint, {1.25, 1.0, 45.0}, {1.0, 1.0, 0.0}));
    CHECK_FALSE(footprints_overlap(footprint, {1.0, 1.0, 0.0}, {5.0, 5.0, 0.0}));
}
