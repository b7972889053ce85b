// A pathfinder with a map ([pathfinder] map): each goal's route planned on the costmap, goals in
// walls refused, range readings that block the route planned around, a robot boxed in stopping
// and saying so, the safety layer's stop, and the planner's corners claiming no arrival.
#include "pathfinder.hpp"
#include "pathfinder_config.hpp"
#include "planning_messages.hpp"
#include "readings.hpp"

#include "map_file.hpp"  // diddy::map's

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace diddy::pathfinder;
using Catch::Matchers::Contains;

namespace {

PathfinderSettings on_map(const std::string& name) {
    PathfinderSettings settings;
    settings.planning.map_file = std::string(MAPS_DIR) + "/" + name + ".yaml";
    settings.planning.map = std::make_shared<const diddy::map::OccupancyGrid>(diddy::map::load_map(settings.planning.map_file));
    return settings;
}

// A range sensor's reading as the range component makes it: looking `yaw_deg` left of forward.
Reading range(int64_t utime, double range_m, bool echo, double yaw_deg = 0.0, const std::string& sensor = "range_front") {
    return {utime, sensor, 0, {{"range", range_m}, {"echo", echo ? 1.0 : 0.0}, {"mount_x", 0.12}, {"mount_y", 0.0},
                               {"mount_yaw", yaw_deg}, {"cone", 15.0}}};
}

// One group at `utime`, standing, facing `bearing`.
std::vector<ProcessedGroup> group(Pathfinder& pathfinder, int64_t utime, double bearing = 90.0) {
    pathfinder.on_measurement(test::accelerometer(utime, 0.0), utime);
    return pathfinder.on_measurement(test::magnetometer(utime, bearing), utime).processed;
}

// Whether every leg from the robot through the route keeps off lethal cells.
bool clear_of_obstacles(const Pathfinder& pathfinder) {
    std::deque<Waypoint> route = pathfinder.route().waypoints();
    return !pathfinder.planner()->blocked({pathfinder.estimate().x, pathfinder.estimate().y}, route);
}

}  // namespace

TEST_CASE("planned route: a goal behind furniture gets a route around it, its corners via, the goal last") {
    Pathfinder pathfinder(on_map("room"));
    const auto answer = pathfinder.on_command({route_action::go_to, 8.5, 8.5, 31});
    REQUIRE(answer.outcome.accepted);
    CHECK_THAT(answer.outcome.message, Contains("GOTO (8.5, 8.5) accepted: planned ") && Contains("room.yaml"));
    const auto& route = pathfinder.route().waypoints();
    REQUIRE(route.size() >= 2);
    for (std::size_t i = 0; i + 1 < route.size(); ++i) {
        CHECK(route[i].via);
        CHECK(route[i].request_id == 0);
    }
    CHECK(route.back() == Waypoint{8.5, 8.5, 31, false});
    CHECK(clear_of_obstacles(pathfinder));
    // The answer's route starts where the robot is and ends at the goal.
    REQUIRE(answer.planned.size() == route.size() + 1);
    CHECK(answer.planned.front().x == 1.0);
    CHECK(answer.planned.back().x == 8.5);
}

TEST_CASE("planned route: a goal inside a wall is refused with the pixel, and the route is kept") {
    Pathfinder pathfinder(on_map("arena"));
    REQUIRE(pathfinder.on_command({route_action::go_to, 5.0, 5.0, 1}).outcome.accepted);
    const auto refused = pathfinder.on_command({route_action::go_to, 9.97, 5.0, 2});
    CHECK_FALSE(refused.outcome.accepted);
    CHECK_THAT(refused.outcome.message, Contains("refused GOTO (9.97, 5): ") && Contains("pixel") &&
                                            Contains("route kept ("));
    CHECK(refused.planned.empty());
    CHECK(pathfinder.route().waypoints().back() == Waypoint{5.0, 5.0, 1, false});
}

TEST_CASE("planned route: an APPEND plans from the last goal queued") {
    Pathfinder pathfinder(on_map("arena"));
    REQUIRE(pathfinder.on_command({route_action::go_to, 5.0, 1.0, 1}).outcome.accepted);
    const auto appended = pathfinder.on_command({route_action::append, 5.0, 5.0, 2});
    REQUIRE(appended.outcome.accepted);
    REQUIRE(appended.planned.size() >= 2);
    CHECK(appended.planned.front().x == 5.0);
    CHECK(appended.planned.front().y == 1.0);
    CHECK(pathfinder.route().waypoints().back() == Waypoint{5.0, 5.0, 2, false});
}

TEST_CASE("planned route: an obstacle the sensors see on the route is planned around") {
    Pathfinder pathfinder(on_map("arena"));
    group(pathfinder, 1'000'000);
    REQUIRE(pathfinder.on_command({route_action::go_to, 5.0, 1.0, 3}).outcome.accepted);
    for (const Waypoint& waypoint : pathfinder.route().waypoints()) REQUIRE(waypoint.y == 1.0);  // straight east
    // The front sensor, 0.12 m ahead of the centre at (1, 1) facing east, hears something 1 m on.
    const auto seen = pathfinder.on_measurement(range(1'010'000, 1.0, true), 1'010'000);
    CHECK(seen.rejection.empty());
    CHECK(seen.costmap_changed);
    REQUIRE(seen.route_change);
    CHECK_FALSE(seen.route_change->blocked);
    CHECK_THAT(seen.route_change->message, Contains("planned again") && Contains("1 replan so far"));
    const auto& around = pathfinder.route().waypoints();
    CHECK(std::any_of(around.begin(), around.end(), [](const Waypoint& w) { return w.y != 1.0; }));
    CHECK(around.back() == Waypoint{5.0, 1.0, 3, false});
    CHECK(clear_of_obstacles(pathfinder));
    CHECK(pathfinder.replans() == 1);
    // Seeing it again changes nothing: no second replan.
    const auto again = pathfinder.on_measurement(range(1'020'000, 1.0, true), 1'020'000);
    CHECK_FALSE(again.route_change);
}

TEST_CASE("planned route: a robot boxed in by what it sees stops, drops the route and says so") {
    Pathfinder pathfinder(on_map("arena"));
    group(pathfinder, 1'000'000);
    REQUIRE(pathfinder.on_command({route_action::go_to, 5.0, 5.0, 4}).outcome.accepted);
    // Echoes all round at 0.3 m, a sensor every 10 degrees.
    std::optional<RouteChange> change;
    for (int yaw = -180; yaw < 180 && !(change && change->blocked); yaw += 10) {
        const auto outcome = pathfinder.on_measurement(range(1'010'000, 0.3, true, yaw, "r" + std::to_string(yaw)), 1'010'000);
        if (outcome.route_change) change = outcome.route_change;
    }
    REQUIRE(change);
    CHECK(change->blocked);
    CHECK_THAT(change->message, Contains("boxed in") && Contains("clear the way and send the goal again"));
    CHECK(pathfinder.route().waypoints().empty());
    CHECK(pathfinder.route_problem() == change->message);
    // A new goal it can reach clears the problem; one it cannot is refused.
    CHECK_FALSE(pathfinder.on_command({route_action::go_to, 5.0, 5.0, 5}).outcome.accepted);
}

TEST_CASE("planned route: the safety layer stops the robot short of an echo right ahead") {
    Pathfinder pathfinder(PathfinderSettings{});  // no map: the safety layer works without one
    REQUIRE(pathfinder.on_command({route_action::go_to, 5.0, 1.0, 6}).outcome.accepted);
    auto processed = group(pathfinder, 1'000'000);
    REQUIRE(processed.size() == 1);
    CHECK(processed[0].decision.movement_state == MovementState::forward);
    CHECK(pathfinder.on_measurement(range(1'005'000, 0.10, true), 1'005'000).rejection.empty());
    processed = group(pathfinder, 1'010'000);
    REQUIRE(processed.size() == 1);
    CHECK(processed[0].decision.movement_state == MovementState::stopped);
    CHECK(processed[0].safety_stop == "stopped short: range_front reads 0.1 m ahead (safety_stop_m 0.15)");
    // A sensor looking sideways does not stop it; nor an echo further than the limit.
    pathfinder.on_measurement(range(1'015'000, 0.5, true), 1'015'000);
    pathfinder.on_measurement(range(1'015'000, 0.05, true, 90.0, "range_left"), 1'015'000);
    processed = group(pathfinder, 1'020'000);
    CHECK(processed[0].decision.movement_state == MovementState::forward);
    CHECK(processed[0].safety_stop.empty());
}

TEST_CASE("planned route: an echo beyond the destination does not stop the robot short of it") {
    Pathfinder pathfinder(PathfinderSettings{});
    REQUIRE(pathfinder.on_command({route_action::go_to, 1.11, 1.0, 7}).outcome.accepted);  // 0.11 m east
    // An echo 0.145 m from the sensor, within the stop distance, but 0.265 m from the centre:
    // beyond the goal and the stop distance past it.
    pathfinder.on_measurement(range(1'000'000, 0.145, true), 1'000'000);
    auto processed = group(pathfinder, 1'000'000);
    REQUIRE(processed.size() == 1);
    CHECK(processed[0].decision.movement_state == MovementState::forward);
    // Nearer than the stop distance from the sensor and before the goal: it stops.
    pathfinder.on_measurement(range(1'010'000, 0.10, true), 1'010'000);
    processed = group(pathfinder, 1'010'000);
    CHECK(processed[0].decision.movement_state == MovementState::stopped);
}

TEST_CASE("planned route: a range measurement without its loads is refused with the reason") {
    Pathfinder pathfinder(on_map("arena"));
    Reading broken = range(1'000'000, 1.0, true);
    broken.loads.pop_back();
    CHECK(pathfinder.on_measurement(broken, 1'000'000).rejection == "a range measurement without its 'cone' load");
    broken.loads.push_back({"cone", NAN});
    CHECK(pathfinder.on_measurement(broken, 1'000'000).rejection == "load 'cone' is not finite (nan)");
}

TEST_CASE("planned route: reaching a corner claims no arrival; the goal does") {
    Pathfinder pathfinder(PathfinderSettings{});
    REQUIRE(pathfinder.on_command({route_action::go_to, 1.0, 1.0, 0, true}).outcome.accepted);  // a corner here
    REQUIRE(pathfinder.on_command({route_action::append, 1.02, 1.0, 9}).outcome.accepted);
    const auto processed = group(pathfinder, 1'000'000);
    REQUIRE(processed[0].decision.reached.size() == 2);
    CHECK(processed[0].state.arrival->request_id == 9);

    Pathfinder corner_only(PathfinderSettings{});
    REQUIRE(corner_only.on_command({route_action::go_to, 1.0, 1.0, 0, true}).outcome.accepted);
    CHECK_FALSE(group(corner_only, 1'000'000)[0].state.arrival.has_value());
}

TEST_CASE("planned route: the costmap goes out run-length coded, its runs covering every cell") {
    Pathfinder pathfinder(on_map("room"));
    const auto message = costmap_message(5, "pathfinder", *pathfinder.planner());
    CHECK(message.width == 200);
    CHECK(message.height == 200);
    CHECK(message.map == pathfinder.settings().planning.map_file);
    long cells = 0;
    bool lethal = false;
    for (const auto& run : message.runs) {
        cells += run.length;
        lethal = lethal || run.cost == diddy::costmap_t::LETHAL;
    }
    CHECK(cells == 200L * 200L);
    CHECK(lethal);
    CHECK(message.n_runs == static_cast<int32_t>(message.runs.size()));
    CHECK(message.runs.size() < 200u * 200u / 4u);  // far fewer runs than cells
    CHECK(costmap_cost(254, false) == 100);
    CHECK(costmap_cost(253, false) == 99);
    CHECK(costmap_cost(252, false) == 98);
    CHECK(costmap_cost(1, false) == 1);
    CHECK(costmap_cost(0, true) == -1);
}

TEST_CASE("planned route: a long leg is cut into parts of at most max_leg_m, the robot re-aimed at each") {
    PathfinderSettings settings = on_map("arena");
    settings.planning.max_leg_m = 1.0;
    Pathfinder pathfinder(settings);
    const auto answer = pathfinder.on_command({route_action::go_to, 5.0, 1.0, 3});
    REQUIRE(answer.outcome.accepted);
    const auto& route = pathfinder.route().waypoints();
    REQUIRE(route.size() == 4);  // 4 m east: (2, 1), (3, 1), (4, 1), the goal
    CHECK(route[0] == Waypoint{2.0, 1.0, 0, true});
    CHECK(route[2] == Waypoint{4.0, 1.0, 0, true});
    CHECK(route[3] == Waypoint{5.0, 1.0, 3, false});
}

TEST_CASE("planned route: [pathfinder] map loads the map, takes its extent as the arena, and names a bad file") {
    const std::string arena = std::string(MAPS_DIR) + "/arena.yaml";
    const auto settings = settings_from_config(diddy::Config("pathfinder", toml::parse("map = '" + arena + "'\n"))).logic;
    REQUIRE(settings.planning.map);
    CHECK(settings.arena.max_x == Approx(10.0));
    const auto kept = settings_from_config(
        diddy::Config("pathfinder", toml::parse("map = '" + arena + "'\narena_max_x = 5.0\n"))).logic;
    CHECK(kept.arena.max_x == 5.0);
    CHECK_THROWS_WITH(settings_from_config(diddy::Config("pathfinder", toml::parse("map = 'no/such.yaml'\n"))),
                      Contains("config [pathfinder] map = \"no/such.yaml\": ") && Contains("not found"));
    CHECK_THROWS_WITH(settings_from_config(diddy::Config("pathfinder", toml::parse("map = '" + arena + "'\nstart_x = 0.05\n"))),
                      Contains("start pose (0.05, 1.00) is inside a wall"));
}

TEST_CASE("planned route: a robot within the lethal radius of a wall plans from the nearest clear place") {
    PathfinderSettings settings = on_map("arena");
    settings.estimator.start = {0.24, 1.0, 90.0};  // in a cell 0.15 m from the border wall's cells
    Pathfinder pathfinder(settings);
    REQUIRE(pathfinder.planner()->costmap().lethal_at({0.24, 1.0}));
    const auto answer = pathfinder.on_command({route_action::go_to, 3.0, 1.0, 1});
    REQUIRE(answer.outcome.accepted);
    const Waypoint out = pathfinder.route().waypoints().front();
    CHECK(out.via);
    CHECK(out.x > 0.24);  // away from the wall
    CHECK(std::hypot(out.x - 0.24, out.y - 1.0) <= RoutePlanner::kWayOutM);
    CHECK_FALSE(pathfinder.planner()->costmap().lethal_at({out.x, out.y}));
    // In the wall itself there is no way out: refused.
    settings.estimator.start = {0.05, 1.0, 90.0};
    Pathfinder in_wall(settings);
    const auto refused = in_wall.on_command({route_action::go_to, 3.0, 1.0, 2});
    CHECK_FALSE(refused.outcome.accepted);
    CHECK_THAT(refused.outcome.message, Contains("stands in the wall") && Contains("back the robot out of it"));
}
