// The obstacle benchmark's sampler (bench/navigation/obstacle_scenario.hpp): on every shipped
// map its starts and goals are free for the robot and reachable, and its unknown box lies
// across the planned route, away from both ends, without closing every way.
#include "obstacle_scenario.hpp"

#include "footprint.hpp"
#include "grid_planner.hpp"
#include "map_file.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>

using namespace diddy;

namespace {

const map::Footprint kDiddyBorg{0.24, 0.20};

bool box_crosses(const std::vector<map::WorldPoint>& route, const map::Box& box) {
    // Samples every leg at 1 cm: the route passes inside the box somewhere.
    for (std::size_t i = 0; i + 1 < route.size(); ++i) {
        const double length = std::hypot(route[i + 1].x - route[i].x, route[i + 1].y - route[i].y);
        for (double s = 0.0; s <= length; s += 0.01) {
            const double t = length > 0 ? s / length : 0.0;
            const double x = route[i].x + t * (route[i + 1].x - route[i].x);
            const double y = route[i].y + t * (route[i + 1].y - route[i].y);
            if (x >= box.x_min && x <= box.x_max && y >= box.y_min && y <= box.y_max) return true;
        }
    }
    return false;
}

}  // namespace

TEST_CASE("the obstacle benchmark's starts and goals are free and reachable on every shipped map") {
    const std::string name = GENERATE("arena", "room", "warehouse");
    const bool with_box = GENERATE(false, true);
    CAPTURE(name, with_box);
    const map::OccupancyGrid grid = map::load_map(std::string(MAPS_DIR) + "/" + name + ".yaml");
    const planning::Costmap costmap(grid, kDiddyBorg);
    std::mt19937_64 random(7);
    for (int run = 0; run < 5; ++run) {
        const auto scenario = navigation::sample_scenario(costmap, random, with_box);
        REQUIRE(scenario);
        CHECK_FALSE(costmap.lethal_at(scenario->start));
        CHECK_FALSE(costmap.lethal_at(scenario->goal));
        CHECK_FALSE(map::where_blocked(grid, kDiddyBorg, {scenario->start.x, scenario->start.y, scenario->start_bearing_deg}));
        CHECK(navigation::can_turn_in_place(grid, kDiddyBorg, scenario->start));
        CHECK(std::hypot(scenario->goal.x - scenario->start.x, scenario->goal.y - scenario->start.y) >= 1.0);
        const planning::PlanResult on_map = planning::plan_route(costmap, scenario->start, scenario->goal);
        REQUIRE(on_map.route);
        CHECK(scenario->planned_m == on_map.route->length_m);
        CHECK(scenario->shortest_grid_m > 0.0);
        REQUIRE(scenario->box.has_value() == with_box);
        if (!with_box) continue;
        const map::Box& box = *scenario->box;
        const map::WorldPoint centre{(box.x_min + box.x_max) / 2, (box.y_min + box.y_max) / 2};
        CHECK(std::hypot(centre.x - scenario->start.x, centre.y - scenario->start.y) >= 1.0);
        CHECK(std::hypot(centre.x - scenario->goal.x, centre.y - scenario->goal.y) >= 1.0);
        CHECK(box_crosses(on_map.route->waypoints, box));
        // The world with the box still has a way, and the box stands on neither end.
        const planning::Costmap world(navigation::world_of(grid, *scenario), kDiddyBorg);
        CHECK_FALSE(world.lethal_at(scenario->start));
        CHECK_FALSE(world.lethal_at(scenario->goal));
        CHECK(planning::plan_route(world, scenario->start, scenario->goal).route);
    }
}

TEST_CASE("the obstacle benchmark's start must leave room to turn in place") {
    const map::OccupancyGrid grid = map::load_map(std::string(MAPS_DIR) + "/warehouse.yaml");
    // Aisle 1 beside the end of shelf 2 (x from 4.50): a cell that is not lethal, but its
    // corner, turning, reaches 4.50 (warehouse seed 53 of the benchmark touched there).
    CHECK_FALSE(navigation::can_turn_in_place(grid, kDiddyBorg, {4.345, 6.19}));
    CHECK(navigation::can_turn_in_place(grid, kDiddyBorg, {4.25, 6.3}));  // the aisle's middle
    CHECK(map::where_blocked(grid, kDiddyBorg, {4.345, 6.19, 270.0}) == std::nullopt);  // facing west it stands clear
    // 0.153 m from the corner of shelf 5's top end (7.6, 9.4): inside the corners' reach
    // (0.156 m) over only a few degrees of the turn (seed 366 touched it).
    CHECK_FALSE(navigation::can_turn_in_place(grid, kDiddyBorg, {7.63, 9.55}));
}

TEST_CASE("the obstacle benchmark's scenarios come from the seed alone") {
    const map::OccupancyGrid grid = map::load_map(std::string(MAPS_DIR) + "/room.yaml");
    const planning::Costmap costmap(grid, kDiddyBorg);
    std::mt19937_64 first(3), second(3);
    const auto a = navigation::sample_scenario(costmap, first, true);
    const auto b = navigation::sample_scenario(costmap, second, true);
    REQUIRE((a && b));
    CHECK(a->start.x == b->start.x);
    CHECK(a->goal.y == b->goal.y);
    CHECK(a->start_bearing_deg == b->start_bearing_deg);
    CHECK(a->box == b->box);
}
