// Range readings on the costmap's obstacle layer (range_cone.hpp, Costmap::apply_range): what a
// cone clears and marks, that the map's walls stay, and that re-inflating only the changed
// region gives the costs a full inflation gives.

#include "costmap.hpp"
#include "planning_fixtures.hpp"
#include "range_cone.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>

using namespace diddy::planning;
using diddy::map::Cell;
using diddy::map::WorldPoint;
using diddy::planning::test::drawn_grid;
using diddy::planning::test::empty_grid;
using diddy::planning::test::kDiddyBorg;
using diddy::planning::test::nav2_inscribed;

namespace {

// 5 m x 5 m of free cells; the sensor at (2.5, 0.5) looks north along x = 2.5.
const WorldPoint kSensor{2.5, 0.5};

RangeReading echo_north(double range_m, double bearing_deg = 0.0) {
    return RangeReading{kSensor, bearing_deg, 15.0, range_m, true, 4.0};
}

RangeReading no_echo_north(double max_range_m = 4.0) { return RangeReading{kSensor, 0.0, 15.0, 0.0, false, max_range_m}; }

double distance_to(const diddy::map::OccupancyGrid& grid, Cell cell, WorldPoint from) {
    const WorldPoint c = grid.center_of(cell);
    return std::hypot(c.x - from.x, c.y - from.y);
}

// The angle between the beam's axis (north) and the cell's centre, degrees.
double off_axis_deg(const diddy::map::OccupancyGrid& grid, Cell cell) {
    const WorldPoint c = grid.center_of(cell);
    return std::abs(std::atan2(c.x - kSensor.x, c.y - kSensor.y)) * 180.0 / std::numbers::pi;
}

}  // namespace

TEST_CASE("range cone: a cone reading 2 m clears the cells before 2 m and marks the arc at 2 m") {
    const auto grid = empty_grid(100, 100);
    const ConeCells cells = cone_cells(grid, echo_north(2.0));
    REQUIRE_FALSE(cells.clear.empty());
    REQUIRE_FALSE(cells.mark.empty());
    const double half_diagonal = 0.05 * std::sqrt(2.0) / 2.0;
    const Cell own = *grid.cell_at(kSensor);
    for (const Cell cell : cells.clear) {
        CHECK(distance_to(grid, cell, kSensor) < 2.0);
        // Inside the cone, or one of the two columns the axis x = 2.5 runs between.
        const double x = grid.center_of(cell).x;
        if (cell != own && x != Approx(2.475) && x != Approx(2.525)) CHECK(off_axis_deg(grid, cell) <= 7.5 + 1e-9);
    }
    for (const Cell cell : cells.mark) CHECK(std::abs(distance_to(grid, cell, kSensor) - 2.0) <= half_diagonal);
    // The arc's middle, (2.5, 2.5), and its ends at 7.5 degrees either side.
    const auto marked = [&](WorldPoint point) {
        return std::find(cells.mark.begin(), cells.mark.end(), *grid.cell_at(point)) != cells.mark.end();
    };
    CHECK(marked({2.51, 2.49}));  // the arc passes x = 2.51 at y = 2.49997
    CHECK(marked({2.5 + 2.0 * std::sin(7.5 * std::numbers::pi / 180), 0.5 + 2.0 * std::cos(7.5 * std::numbers::pi / 180)}));
    CHECK(marked({2.5 - 2.0 * std::sin(7.5 * std::numbers::pi / 180), 0.5 + 2.0 * std::cos(7.5 * std::numbers::pi / 180)}));
    // Every cell on the axis from the sensor to just before the arc is cleared.
    const auto cleared = [&](WorldPoint point) {
        return std::find(cells.clear.begin(), cells.clear.end(), *grid.cell_at(point)) != cells.clear.end();
    };
    for (double y = 0.5; y < 2.45; y += 0.05) CHECK(cleared({2.51, y}));
    CHECK_FALSE(cleared({2.51, 2.6}));
    CHECK_FALSE(cleared({3.0, 1.0}));  // 45 degrees off the axis
    // Nothing is both.
    for (const Cell cell : cells.mark) CHECK(std::find(cells.clear.begin(), cells.clear.end(), cell) == cells.clear.end());
}

TEST_CASE("range cone: no echo clears the cone to the maximum range and marks nothing") {
    const auto grid = empty_grid(100, 100);
    const ConeCells cells = cone_cells(grid, no_echo_north(4.0));
    CHECK(cells.mark.empty());
    double furthest = 0.0;
    for (const Cell cell : cells.clear) furthest = std::max(furthest, distance_to(grid, cell, kSensor));
    CHECK(furthest < 4.0);
    CHECK(furthest > 3.9);
}

TEST_CASE("range cone: the sensor's own cell is cleared; cells beyond the grid are left out") {
    const auto grid = empty_grid(100, 100);
    const ConeCells near = cone_cells(grid, echo_north(0.02));
    const Cell own = *grid.cell_at(kSensor);
    const bool cleared = std::find(near.clear.begin(), near.clear.end(), own) != near.clear.end();
    const bool marked = std::find(near.mark.begin(), near.mark.end(), own) != near.mark.end();
    CHECK((cleared || marked));
    const ConeCells south = cone_cells(grid, RangeReading{kSensor, 180.0, 15.0, 3.0, true, 4.0});
    CHECK(south.mark.empty());  // the arc at 3 m lies beyond the grid's bottom edge
    for (const Cell cell : south.clear) CHECK(grid.contains(cell));
}

TEST_CASE("range cone: an echo marks the obstacle layer; a longer reading clears it again") {
    Costmap costmap(empty_grid(100, 100), kDiddyBorg, nav2_inscribed());
    const Cell at_one_metre = *costmap.grid().cell_at({2.51, 1.49});  // the arc's middle
    CHECK(costmap.apply_range(echo_north(1.0)));
    CHECK(costmap.is_sensed(at_one_metre));
    CHECK(costmap.cost(at_one_metre) == kObstacleCost);
    CHECK(costmap.lethal_at({2.5, 1.4}));  // inflated
    const auto near = costmap.obstacle_near_at({2.5, 1.5});
    REQUIRE(near);
    CHECK(near->kind == ObstacleKind::sensed);
    CHECK(describe(*near, costmap.grid()).rfind("an obstacle the range sensors saw at (2.", 0) == 0);

    CHECK(costmap.apply_range(echo_north(2.0)));
    CHECK_FALSE(costmap.is_sensed(at_one_metre));
    CHECK(costmap.cost(at_one_metre) == kFreeCost);
    CHECK(costmap.is_sensed(*costmap.grid().cell_at({2.51, 2.49})));
}

TEST_CASE("range cone: apply_range says whether anything changed") {
    Costmap costmap(empty_grid(100, 100), kDiddyBorg, nav2_inscribed());
    const auto first = costmap.revision();
    CHECK_FALSE(costmap.apply_range(no_echo_north()));  // nothing to clear
    CHECK(costmap.apply_range(echo_north(1.5)));
    CHECK(costmap.revision() == first + 1);
    CHECK_FALSE(costmap.apply_range(echo_north(1.5)));  // the same reading again
    CHECK(costmap.revision() == first + 1);
    CHECK(costmap.apply_range(no_echo_north()));
    CHECK_FALSE(costmap.is_sensed(*costmap.grid().cell_at({2.5, 2.0})));
}

TEST_CASE("range cone: the cone outside the reading's width keeps what it had") {
    Costmap costmap(empty_grid(100, 100), kDiddyBorg, nav2_inscribed());
    CHECK(costmap.apply_range(echo_north(1.0, 30.0)));  // an obstacle 30 degrees east of north
    const Cell side = *costmap.grid().cell_at({2.5 + std::sin(std::numbers::pi / 6), 0.5 + std::cos(std::numbers::pi / 6)});
    REQUIRE(costmap.is_sensed(side));
    costmap.apply_range(no_echo_north());
    CHECK(costmap.is_sensed(side));
}

TEST_CASE("range cone: the map's walls are never cleared, nor what they hide") {
    std::vector<std::string> rows(100, std::string(100, '.'));
    for (int column = 45; column < 55; ++column) rows[69][static_cast<std::size_t>(column)] = '#';  // y 1.50 to 1.55
    Costmap costmap(drawn_grid(rows), kDiddyBorg, nav2_inscribed());
    const Cell wall{50, 69};
    const Cell arc{50, 30};  // x 2.50-2.55, y 3.45-3.50: on the arc at 3 m, behind the wall from the sensor
    const std::uint8_t before = costmap.cost({50, 72});
    CHECK_FALSE(costmap.apply_range(no_echo_north()));  // the wall is in the cone's way: nothing changes
    CHECK(costmap.apply_range(echo_north(3.0)));        // marks the arc at 3 m, beyond the wall
    CHECK(costmap.is_sensed(arc));
    CHECK(costmap.is_obstacle(wall));
    // No echo from behind the wall: the wall hides the arc, so it stays (a shelf between the
    // robot and a box it saw before does not clear the box).
    CHECK_FALSE(costmap.apply_range(no_echo_north()));
    CHECK(costmap.is_sensed(arc));
    // From in front of the wall the arc is in sight: no echo clears it, and never the wall.
    CHECK(costmap.apply_range(RangeReading{{2.5, 2.0}, 0.0, 15.0, 0.0, false, 4.0}));
    CHECK_FALSE(costmap.is_sensed(arc));
    CHECK_FALSE(costmap.apply_range(RangeReading{{2.5, 2.0}, 180.0, 15.0, 0.0, false, 4.0}));  // towards the wall
    CHECK(costmap.is_obstacle(wall));
    CHECK_FALSE(costmap.is_sensed(wall));
    CHECK(costmap.cost(wall) == kObstacleCost);
    CHECK(costmap.cost({50, 72}) == before);
    CHECK(costmap.clear_sensed());  // the arc's ends, outside that cone, were still sensed
    CHECK(costmap.is_obstacle(wall));
}

TEST_CASE("range cone: the cells beside a wall's shadow are cleared, those in it are not") {
    // A wall of 0.5 m across x 2.25-2.75 at y 1.5: from (2.5, 0.5) a 60-degree cone north sees
    // past its ends on both sides, and the wall hides the middle.
    std::vector<std::string> rows(100, std::string(100, '.'));
    for (int column = 45; column < 55; ++column) rows[69][static_cast<std::size_t>(column)] = '#';
    const diddy::map::OccupancyGrid grid = drawn_grid(rows);
    const ConeCells cells = cone_cells(grid, RangeReading{kSensor, 0.0, 60.0, 0.0, false, 4.0});
    const auto cleared = [&](Cell cell) { return std::find(cells.clear.begin(), cells.clear.end(), cell) != cells.clear.end(); };
    CHECK(cleared({50, 75}));        // (2.525, 1.225): in front of the wall
    CHECK_FALSE(cleared({50, 69}));  // the wall
    CHECK_FALSE(cleared({50, 60}));  // (2.525, 1.975): behind it
    CHECK(cleared({35, 60}));        // (1.775, 1.975): past its west end, in the cone
    CHECK(cleared({65, 60}));        // (3.275, 1.975): past its east end
}

TEST_CASE("range cone: re-inflating the changed region gives the costs of inflating everything") {
    Costmap costmap(empty_grid(100, 100), kDiddyBorg, nav2_inscribed());
    std::mt19937 random(25);
    std::uniform_real_distribution<double> place(0.3, 4.7), bearing(0.0, 360.0), range(0.1, 4.5);
    std::bernoulli_distribution echo(0.7);
    for (int reading = 0; reading < 200; ++reading)
        costmap.apply_range(RangeReading{{place(random), place(random)}, bearing(random), 15.0, range(random), echo(random), 4.0});

    // The same obstacles as walls of a map, inflated in one go.
    std::vector<std::string> rows(100, std::string(100, '.'));
    int sensed = 0;
    for (int row = 0; row < 100; ++row)
        for (int column = 0; column < 100; ++column)
            if (costmap.is_sensed({column, row})) {
                rows[static_cast<std::size_t>(row)][static_cast<std::size_t>(column)] = '#';
                ++sensed;
            }
    REQUIRE(sensed > 0);
    const Costmap whole(drawn_grid(rows), kDiddyBorg, nav2_inscribed());
    CHECK(costmap.costs() == whole.costs());

    CHECK(costmap.clear_sensed());
    CHECK(costmap.costs() == Costmap(empty_grid(100, 100), kDiddyBorg, nav2_inscribed()).costs());
}

TEST_CASE("range cone: a sensor's mount turns with the robot into the world") {
    // Facing east (90): forward is +x, left is +y; a sensor yawed 90 counter-clockwise looks north.
    const RangeReading east = reading_from_robot({1.0, 2.0, 90.0}, SensorMount{0.10, 0.05, 90.0}, 1.5, true);
    CHECK(east.origin.x == Approx(1.10));
    CHECK(east.origin.y == Approx(2.05));
    CHECK(east.bearing_deg == Approx(0.0).margin(1e-9));
    CHECK(east.range_m == 1.5);
    CHECK(east.echo);
    CHECK(east.cone_deg == 15.0);
    CHECK(east.max_range_m == 4.0);
    // Facing north: left is -x; a rear sensor (yaw 180) looks south.
    const RangeReading rear = reading_from_robot({1.0, 2.0, 0.0}, SensorMount{-0.12, 0.03, 180.0}, 0.0, false, 20.0, 3.0);
    CHECK(rear.origin.x == Approx(0.97));
    CHECK(rear.origin.y == Approx(1.88));
    CHECK(rear.bearing_deg == Approx(180.0));
    CHECK(reading_from_robot({0.0, 0.0, 10.0}, SensorMount{0.0, 0.0, 30.0}, 1.0, true).bearing_deg == Approx(340.0));
    CHECK(rear.cone_deg == 20.0);
    CHECK(rear.max_range_m == 3.0);
}

TEST_CASE("range cone: an echo off a wall of the map is that wall: nothing beside it is marked") {
    // A wall across the grid 1 m north of the sensor (at y 0.5): its face at y 1.5.
    std::vector<std::string> rows(100, std::string(100, '.'));
    for (int column = 0; column < 100; ++column) rows[69][column] = '#';  // y 1.50 to 1.55
    Costmap costmap(drawn_grid(rows), kDiddyBorg);  // the default tolerance, 0.10 m
    CHECK_FALSE(costmap.apply_range(echo_north(1.0)));  // the arc lands in front of the face
    CHECK_FALSE(costmap.is_sensed(*costmap.grid().cell_at({2.51, 1.49})));
    // Half a metre short of the wall the same echo is an obstacle the map does not have.
    CHECK(costmap.apply_range(echo_north(0.5)));
    CHECK(costmap.is_sensed(*costmap.grid().cell_at({2.51, 0.99})));
    // With no tolerance every echo is marked, the wall's too (Nav2's obstacle layer).
    Costmap marking_all(drawn_grid(rows), kDiddyBorg, nav2_inscribed());
    CHECK(marking_all.apply_range(echo_north(1.0)));
}
