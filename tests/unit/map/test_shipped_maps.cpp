// The maps in maps/ (scripts/make-maps.py writes them): what docs/maps.md says of each.

#include "footprint.hpp"
#include "map_file.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

using namespace diddy::map;

namespace {

const std::filesystem::path kMaps = MAPS_DIR;
const Footprint kDiddyBorg{0.24, 0.20};

// The prototype run's start (1, 1), facing east (bearing 90).
const Pose kStart{1.0, 1.0, 90.0};

void check_arena_size(const OccupancyGrid& grid) {
    CHECK(grid.width() == 200);
    CHECK(grid.height() == 200);
    CHECK(grid.resolution() == 0.05);
    CHECK(grid.origin().x == 0.0);
    CHECK(grid.origin().y == 0.0);
}

// The 0.10 m border: two pixels of wall at every edge, free just inside.
void check_border(const OccupancyGrid& grid) {
    for (const Cell wall : {Cell{0, 0}, Cell{1, 100}, Cell{100, 0}, Cell{100, 1}, Cell{199, 199}, Cell{198, 50}})
        CHECK(grid.occupancy(wall) == Occupancy::occupied);
    CHECK(grid.occupancy_at({0.05, 5.0}) == Occupancy::occupied);
    CHECK(grid.occupancy_at({9.95, 5.0}) == Occupancy::occupied);
    CHECK(grid.occupancy_at({5.0, 0.05}) == Occupancy::occupied);
    CHECK(grid.occupancy_at({5.0, 9.95}) == Occupancy::occupied);
}

// Free cells along the segment from `from` to `to`, for the footprint turned along it.
bool clear_line(const OccupancyGrid& grid, WorldPoint from, WorldPoint to) {
    const double bearing_deg = std::atan2(to.x - from.x, to.y - from.y) * 180.0 / std::numbers::pi;
    for (int step = 0; step <= 100; ++step) {
        const double t = step / 100.0;
        if (where_blocked(grid, kDiddyBorg, {from.x + t * (to.x - from.x), from.y + t * (to.y - from.y), bearing_deg}))
            return false;
    }
    return true;
}

}  // namespace

TEST_CASE("shipped maps: the arena is 10 m x 10 m, empty inside its walls") {
    const OccupancyGrid grid = load_map(kMaps / "arena.yaml");
    check_arena_size(grid);
    check_border(grid);
    CHECK(grid.source() == kMaps / "arena.pgm");
    int occupied = 0;
    for (int row = 2; row < 198; ++row)
        for (int column = 2; column < 198; ++column) occupied += grid.occupancy({column, row}) != Occupancy::free;
    CHECK(occupied == 0);
    CHECK_NOTHROW(check_start_pose(grid, kDiddyBorg, kStart));
}

TEST_CASE("shipped maps: the room has furniture and a clear way from the start to the goal") {
    const OccupancyGrid grid = load_map(kMaps / "room.yaml");
    check_arena_size(grid);
    check_border(grid);
    CHECK(grid.occupancy_at({5.8, 5.0}) == Occupancy::occupied);  // the dining table
    CHECK(grid.occupancy_at({2.0, 9.5}) == Occupancy::occupied);  // the sofa
    CHECK(grid.occupancy_at({9.7, 4.0}) == Occupancy::occupied);  // the shelf on the right wall
    CHECK_NOTHROW(check_start_pose(grid, kDiddyBorg, kStart));
    CHECK_NOTHROW(check_start_pose(grid, kDiddyBorg, {2.5, 3.5, 90.0}));  // the prototype run's goal
    CHECK(clear_line(grid, {1.0, 1.0}, {2.5, 3.5}));
}

TEST_CASE("shipped maps: the warehouse's aisles are 0.50 m, wide enough for two robots side by side") {
    const OccupancyGrid grid = load_map(kMaps / "warehouse.yaml");
    check_arena_size(grid);
    check_border(grid);
    CHECK_NOTHROW(check_start_pose(grid, kDiddyBorg, kStart));
    // The first shelf spans x 2.7..3.1, the second 3.6..4.0; the aisle between them 3.1..3.6.
    CHECK(grid.occupancy_at({2.9, 3.0}) == Occupancy::occupied);
    CHECK(grid.occupancy_at({3.8, 8.0}) == Occupancy::occupied);
    CHECK(grid.occupancy_at({3.12, 3.0}) == Occupancy::free);
    CHECK(grid.occupancy_at({3.58, 3.0}) == Occupancy::free);
    // Two DiddyBorgs, 0.20 m wide, driving north side by side in it, with 0.05 m to spare on each side.
    CHECK_FALSE(where_blocked(grid, kDiddyBorg, {3.25, 4.0, 0.0}));
    CHECK_FALSE(where_blocked(grid, kDiddyBorg, {3.45, 4.0, 0.0}));
    // One robot across the aisle (0.24 m long) fits too, but a third beside two does not.
    CHECK(where_blocked(grid, {0.60, 0.20}, {3.35, 4.0, 90.0}));
    // The cross aisle (y 5.5..6.1) runs from the loading area to the right wall.
    CHECK(clear_line(grid, {1.5, 5.8}, {9.6, 5.8}));
    // The loading area joins the aisles from below.
    CHECK(clear_line(grid, {1.0, 1.0}, {3.35, 1.8}));
    CHECK(clear_line(grid, {3.35, 1.8}, {3.35, 9.65}));
}

TEST_CASE("shipped maps: every map's YAML names a PGM beside it") {
    for (const char* name : {"arena", "room", "warehouse"}) {
        INFO(name);
        CHECK(load_map(kMaps / (std::string(name) + ".yaml")).source() == kMaps / (std::string(name) + ".pgm"));
    }
}
