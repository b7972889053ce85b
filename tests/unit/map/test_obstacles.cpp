// Obstacles the map does not have, painted into a copy of it: which cells a box takes, and the
// boxes that cannot be placed.
#include "obstacles.hpp"

#include <catch2/catch.hpp>

using namespace diddy::map;

namespace {

// 4 x 3 cells of 0.5 m from (1, 2): x [1, 3], y [2, 3.5]; all free.
OccupancyGrid free_grid() { return OccupancyGrid(4, 3, 0.5, {1.0, 2.0}, std::vector<std::int8_t>(12, 0)); }

}  // namespace

TEST_CASE("a box takes every cell it overlaps with an area, and no cell it only touches") {
    const OccupancyGrid world = with_obstacles(free_grid(), {{"parcel", 1.5, 2.0, 2.2, 2.5}});
    // Columns 1 (x 1.5-2.0) and 2 (x 2.0-2.5, overlapped up to 2.2); the bottom row (y 2-2.5, row 2).
    CHECK(world.occupancy({1, 2}) == Occupancy::occupied);
    CHECK(world.occupancy({2, 2}) == Occupancy::occupied);
    CHECK(world.occupancy({0, 2}) == Occupancy::free);  // touches x = 1.5 only
    CHECK(world.occupancy({3, 2}) == Occupancy::free);
    CHECK(world.occupancy({1, 1}) == Occupancy::free);  // touches y = 2.5 only
    CHECK(world.source() == free_grid().source());
}

TEST_CASE("a box whose edges lie on cell lines takes no cell beyond them, whatever the rounding") {
    // 0.7 / 0.05 is 13.999999999999998 in doubles: the row below y = 0.7 is only touched.
    const OccupancyGrid grid(40, 40, 0.05, {0.0, 0.0}, std::vector<std::int8_t>(1600, 0));
    const OccupancyGrid world = with_obstacles(grid, {{"dropped", 1.65, 0.7, 1.85, 1.3}});
    const auto row_up = [&](int up) { return grid.height() - 1 - up; };
    CHECK(world.occupancy({33, row_up(14)}) == Occupancy::occupied);  // x 1.65-1.70, y 0.70-0.75
    CHECK(world.occupancy({33, row_up(13)}) == Occupancy::free);      // y 0.65-0.70
    CHECK(world.occupancy({36, row_up(25)}) == Occupancy::occupied);  // y 1.25-1.30
    CHECK(world.occupancy({36, row_up(26)}) == Occupancy::free);      // y 1.30-1.35
    CHECK(world.occupancy({32, row_up(20)}) == Occupancy::free);      // x 1.60-1.65
    CHECK(world.occupancy({37, row_up(20)}) == Occupancy::free);      // x 1.85-1.90
}

TEST_CASE("painting obstacles leaves the map's own cells as they are") {
    std::vector<std::int8_t> values(12, 0);
    values[0] = 100;  // top-left wall
    values[5] = -1;   // unknown
    const OccupancyGrid map(4, 3, 0.5, {1.0, 2.0}, values);
    const OccupancyGrid world = with_obstacles(map, {{"", 2.5, 2.0, 3.0, 2.5}});
    CHECK(world.occupancy({0, 0}) == Occupancy::occupied);
    CHECK(world.occupancy({1, 1}) == Occupancy::unknown);
    CHECK(world.occupancy({3, 2}) == Occupancy::occupied);
    CHECK(map.occupancy({3, 2}) == Occupancy::free);  // the map itself is not touched
}

TEST_CASE("a box that is empty, inverted, not a number or beyond the map is refused with the fix") {
    const OccupancyGrid grid = free_grid();
    CHECK_FALSE(box_problem(grid, {"", 1.0, 2.0, 3.0, 3.5}));  // the whole map
    CHECK(box_problem(grid, {"", 2.0, 2.5, 1.5, 3.0}) ==
          "box (2, 2.5)-(1.5, 3) is empty: give the lower-left corner first, then the upper-right");
    CHECK(box_problem(grid, {"", 2.0, 2.5, 2.0, 3.0}).has_value());
    CHECK(box_problem(grid, {"", 2.0, 2.5, NAN, 3.0}) == "box (2, 2.5)-(nan, 3) has a corner that is not a number");
    CHECK(box_problem(grid, {"", 2.5, 3.0, 3.5, 3.2}) ==
          "box (2.5, 3)-(3.5, 3.2) reaches beyond the map, which spans x [1, 3] y [2, 3.5]");
}
