#include "occupancy_grid.hpp"

#include "map_error.hpp"

#include <catch2/catch.hpp>

using namespace diddy::map;

namespace {

// 3 columns, 2 rows, 0.5 m cells, its bottom-left corner at (1, 2): it spans x 1..2.5, y 2..3.
OccupancyGrid small_grid() {
    return OccupancyGrid(3, 2, 0.5, {1.0, 2.0}, {kOccupiedValue, kFreeValue, kFreeValue,  // the top row
                                                 kFreeValue, 40, kUnknownValue},
                         "small.pgm");
}

}  // namespace

TEST_CASE("occupancy grid: the top row of the image is the largest y") {
    const OccupancyGrid grid = small_grid();
    CHECK(grid.cell_at({1.1, 2.9}) == Cell{0, 0});  // top left
    CHECK(grid.cell_at({1.1, 2.1}) == Cell{0, 1});  // bottom left
    CHECK(grid.cell_at({2.4, 2.1}) == Cell{2, 1});  // bottom right
    CHECK(grid.center_of({0, 0}).x == Approx(1.25));
    CHECK(grid.center_of({0, 0}).y == Approx(2.75));
    CHECK(grid.center_of({2, 1}).x == Approx(2.25));
    CHECK(grid.center_of({2, 1}).y == Approx(2.25));
}

TEST_CASE("occupancy grid: a point on a cell border belongs to the cell above and to the right") {
    const OccupancyGrid grid = small_grid();
    CHECK(grid.cell_at({1.5, 2.5}) == Cell{1, 0});
    CHECK(grid.cell_at({1.0, 2.0}) == Cell{0, 1});
}

TEST_CASE("occupancy grid: beyond the edge there is no cell, and the place is outside") {
    const OccupancyGrid grid = small_grid();
    CHECK_FALSE(grid.cell_at({0.99, 2.5}));
    CHECK_FALSE(grid.cell_at({2.5, 2.5}));  // the right edge is the next cell's
    CHECK_FALSE(grid.cell_at({1.5, 3.0}));  // and so is the top edge
    CHECK_FALSE(grid.cell_at({1.5, 1.99}));
    CHECK(grid.occupancy_at({3.0, 2.5}) == Occupancy::outside);
    CHECK(grid.occupancy({-1, 0}) == Occupancy::outside);
    CHECK(grid.unbounded_cell_at({0.9, 3.1}) == Cell{-1, -1});
}

TEST_CASE("occupancy grid: 100 is occupied, -1 unknown, anything else free") {
    const OccupancyGrid grid = small_grid();
    CHECK(grid.occupancy_at({1.1, 2.9}) == Occupancy::occupied);
    CHECK(grid.occupancy_at({1.6, 2.9}) == Occupancy::free);
    CHECK(grid.occupancy_at({1.6, 2.1}) == Occupancy::free);  // 40: a scale map's in-between value
    CHECK(grid.value({1, 1}) == 40);
    CHECK(grid.occupancy_at({2.4, 2.1}) == Occupancy::unknown);
    CHECK(grid.source() == "small.pgm");
}

TEST_CASE("occupancy grid: values that do not fill the grid are refused") {
    CHECK_THROWS_AS(OccupancyGrid(3, 2, 0.5, {0.0, 0.0}, std::vector<std::int8_t>(5, 0)), MapError);
    CHECK_THROWS_AS(OccupancyGrid(3, 2, 0.0, {0.0, 0.0}, std::vector<std::int8_t>(6, 0)), MapError);
}
