// The costmap's layers and inflation (core/planning/costmap.hpp) on hand-made grids.

#include "costmap.hpp"
#include "planning_fixtures.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace diddy::planning;
using diddy::planning::test::drawn_grid;
using diddy::planning::test::empty_grid;
using diddy::planning::test::kDiddyBorg;
using diddy::planning::test::nav2_inscribed;
using diddy::map::Cell;

namespace {

// 41 x 41 cells of 0.05 m with one wall cell in the middle, (20, 20): the edge is 1 m away,
// beyond the inflation radius.
diddy::map::OccupancyGrid one_wall_cell() {
    std::vector<std::string> rows(41, std::string(41, '.'));
    rows[20][20] = '#';
    return drawn_grid(rows);
}

// Nav2's decay beyond the inscribed radius 0.10 m, at the default scaling 10 per metre.
int decayed(double distance_m) { return static_cast<int>(252 * std::exp(-10.0 * (distance_m - 0.10))); }

}  // namespace

TEST_CASE("costmap: a wall cell is an obstacle, lethal within the inscribed radius, decaying to the inflation radius") {
    const Costmap costmap(one_wall_cell(), kDiddyBorg, nav2_inscribed());
    CHECK(costmap.lethal_radius_m() == Approx(0.10));
    CHECK(costmap.cost({20, 20}) == kObstacleCost);
    CHECK(costmap.cost({21, 20}) == kInscribedCost);   // 0.05 m
    CHECK(costmap.cost({20, 22}) == kInscribedCost);   // 0.10 m: within the radius, lethal
    CHECK(costmap.cost({21, 21}) == kInscribedCost);   // 0.07 m, diagonal
    CHECK(costmap.cost({23, 20}) == decayed(0.15));    // 152
    CHECK(costmap.cost({22, 22}) == decayed(0.05 * std::sqrt(8.0)));
    CHECK(costmap.cost({20, 26}) == decayed(0.30));    // the inflation radius: still inflated
    CHECK(costmap.cost({20, 27}) == kFreeCost);        // 0.35 m: beyond it
    CHECK(costmap.cost({26, 26}) == kFreeCost);        // 0.42 m
    CHECK(costmap.lethal({22, 20}));
    CHECK_FALSE(costmap.lethal({23, 20}));
    // The nearer, the dearer.
    for (int column = 23; column < 27; ++column) CHECK(costmap.cost({column, 20}) > costmap.cost({column + 1, 20}));
}

TEST_CASE("costmap: the world point's cell gives its cost; beyond the edge is an obstacle") {
    const Costmap costmap(one_wall_cell(), kDiddyBorg, nav2_inscribed());
    // Cell (20, 20) of 41 rows spans x 1.00 to 1.05 and y 1.00 to 1.05.
    CHECK(costmap.cost_at({1.02, 1.03}) == kObstacleCost);
    CHECK(costmap.lethal_at({1.12, 1.03}));
    CHECK_FALSE(costmap.lethal_at({1.17, 1.03}));
    CHECK(costmap.cost_at({-0.01, 1.0}) == kObstacleCost);
    CHECK(costmap.cost({41, 0}) == kObstacleCost);
}

TEST_CASE("costmap: the map's edge inflates like a wall") {
    const Costmap costmap(empty_grid(41, 41), kDiddyBorg, nav2_inscribed());
    CHECK(costmap.cost({0, 20}) == kInscribedCost);  // 0.05 m from the cell beyond the edge
    CHECK(costmap.cost({1, 20}) == kInscribedCost);  // 0.10 m
    CHECK(costmap.cost({2, 20}) == decayed(0.15));
    CHECK(costmap.cost({20, 20}) == kFreeCost);
    const auto near = costmap.obstacle_near({0, 20});
    REQUIRE(near);
    CHECK(near->kind == ObstacleKind::edge);
    CHECK(near->cell == Cell{-1, 20});
    CHECK(describe(*near, costmap.grid()) == "the edge of test.pgm");
}

TEST_CASE("costmap: why a place is lethal names the wall's pixel and the map's file") {
    const Costmap costmap(one_wall_cell(), kDiddyBorg, nav2_inscribed());
    const auto near = costmap.obstacle_near({22, 20});
    REQUIRE(near);
    CHECK(near->cell == Cell{20, 20});
    CHECK(near->kind == ObstacleKind::wall);
    CHECK(near->distance_m == Approx(0.10));
    CHECK(near->center.x == Approx(1.025));
    CHECK(describe(*near, costmap.grid()) == "the wall at pixel (20, 20) of test.pgm");
    CHECK_FALSE(costmap.obstacle_near({30, 30}));
    const auto own = costmap.obstacle_near_at({1.02, 1.02});
    REQUIRE(own);
    CHECK(own->distance_m == 0.0);
}

TEST_CASE("costmap: unknown cells are free by default, walls with allow_unknown off") {
    std::vector<std::string> rows(41, std::string(41, '.'));
    rows[20][20] = '?';
    const Costmap allowing(drawn_grid(rows), kDiddyBorg, nav2_inscribed());
    CHECK(allowing.cost({20, 20}) == kFreeCost);
    CHECK(allowing.cost({21, 20}) == kFreeCost);

    CostmapSettings strict;
    strict.allow_unknown = false;
    const Costmap refusing(drawn_grid(rows), kDiddyBorg, strict);
    CHECK(refusing.cost({20, 20}) == kObstacleCost);
    CHECK(refusing.cost({21, 20}) == kInscribedCost);
    const auto near = refusing.obstacle_near({21, 20});
    REQUIRE(near);
    CHECK(near->kind == ObstacleKind::unknown);
    CHECK(describe(*near, refusing.grid()).find("allow_unknown is off") != std::string::npos);
}

TEST_CASE("costmap: the settings set the inflation radius and the decay") {
    CostmapSettings settings;
    settings.inflation_radius_m = 0.50;
    settings.cost_scaling_per_m = 5.0;
    settings.lethal_radius_m = 0.10;
    const Costmap costmap(one_wall_cell(), kDiddyBorg, settings);
    CHECK(costmap.cost({20, 28}) == static_cast<int>(252 * std::exp(-5.0 * 0.30)));  // 0.40 m
    CHECK(costmap.cost({20, 29}) == static_cast<int>(252 * std::exp(-5.0 * 0.35)));  // 0.45 m
}

TEST_CASE("costmap: half the footprint's diagonal and half a cell is lethal by default, so the robot can turn in place") {
    const Costmap diddyborg(one_wall_cell(), kDiddyBorg);
    CHECK(diddyborg.lethal_radius_m() == Approx(std::hypot(0.24, 0.20) / 2.0 + 0.025));  // 0.181 m
    CHECK(diddyborg.lethal({23, 20}));        // 0.15 m from the wall cell: a corner would touch it turning
    // 3 across and 1 along: 0.158 m centre to centre, beyond the diagonal's 0.156 m, but the
    // wall cell's face is 0.127 m away and a corner, turning, would touch it.
    CHECK(diddyborg.lethal({23, 21}));
    CHECK(diddyborg.lethal({23, 22}));        // 0.180 m centre to centre, 0.15 m to the face
    CHECK_FALSE(diddyborg.lethal({24, 20}));  // 0.20 m
    CHECK_FALSE(diddyborg.lethal({24, 21}));  // 0.206 m
    CostmapSettings nav2;
    nav2.lethal_radius_m = 0.05;  // the narrow footprint's inscribed radius, as Nav2 takes it
    const Costmap narrow(one_wall_cell(), diddy::map::Footprint{0.40, 0.10}, nav2);
    CHECK(narrow.lethal_radius_m() == Approx(0.05));
    CHECK(narrow.lethal({21, 20}));
    CHECK_FALSE(narrow.lethal({22, 20}));
}
