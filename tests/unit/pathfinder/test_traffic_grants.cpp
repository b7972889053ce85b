// A pathfinder driven by a traffic component (traffic = true): its route is the grant, drives
// through its points, stops at the last, and claims the arrival for the move only at the goal;
// it takes no goal of its own, and a CANCEL stops it until traffic sends another move.
#include "navigator.hpp"
#include "pathfinder.hpp"
#include "pathfinder_config.hpp"
#include "readings.hpp"
#include "saved_state.hpp"

#include <catch2/catch.hpp>

using namespace diddy::pathfinder;
using Catch::Matchers::Contains;

namespace {

PathfinderSettings under_traffic() {
    PathfinderSettings settings;
    settings.traffic = true;
    return settings;
}

// One group at `utime` facing east, standing: the robot starts at (1, 1).
std::vector<ProcessedGroup> group(Pathfinder& pathfinder, int64_t utime) {
    pathfinder.on_measurement(test::accelerometer(utime, 0.0), utime);
    return pathfinder.on_measurement(test::magnetometer(utime, 90.0), utime).processed;
}

TrafficGrant grant(int64_t move, bool to_goal, std::vector<std::pair<double, double>> points) {
    return TrafficGrant{move, to_goal, std::move(points)};
}

}  // namespace

TEST_CASE("traffic: the route is the grant, the stop line its one stop, lane corners exact", "[traffic]") {
    Pathfinder pathfinder(under_traffic());
    REQUIRE(pathfinder.on_grant(grant(5, false, {{2.0, 1.0}, {3.0, 1.0}, {3.0, 2.0}, {3.0, 3.0}})));
    const auto& route = pathfinder.route().waypoints();
    REQUIRE(route.size() == 4);
    CHECK(route[0].via);
    CHECK_FALSE(route[0].corner);  // straight on east
    CHECK(route[1].via);
    CHECK(route[1].corner);        // east, then north: reached exactly, not cut
    CHECK(route[2].via);
    CHECK_FALSE(route[2].corner);
    CHECK_FALSE(route[3].via);     // the stop line
    CHECK(route[3].request_id == 0);  // not the goal: reaching it claims no arrival for the move
    // The same grant again (traffic sends each once a second) changes nothing.
    CHECK_FALSE(pathfinder.on_grant(grant(5, false, {{2.0, 1.0}, {3.0, 1.0}, {3.0, 2.0}, {3.0, 3.0}})));
}

TEST_CASE("traffic: the first point is a corner only where the way turns by over 45 degrees", "[traffic]") {
    Pathfinder pathfinder(under_traffic());  // at (1, 1)
    // 4 cm beside the lane, 0.15 m short of its point: 15 degrees off the lane, no corner.
    REQUIRE(pathfinder.on_grant(grant(5, false, {{1.04, 1.15}, {1.04, 1.6}})));
    CHECK_FALSE(pathfinder.route().waypoints().front().corner);
    REQUIRE(pathfinder.on_grant(grant(6, false, {{1.0, 1.5}, {1.5, 1.5}})));  // north, then east
    CHECK(pathfinder.route().waypoints().front().corner);
}

TEST_CASE("traffic: a corner is reached within the aim, a straight point passed within the via radius", "[traffic]") {
    NavigationSettings settings;
    const Navigator navigator(settings);
    const Estimate near = test::estimate_at(2.88, 1.0, 90.0, 0.0);  // 0.12 m short of (3, 1)
    CHECK(navigator.at(near, Waypoint{3.0, 1.0, 0, true, false}));
    CHECK_FALSE(navigator.at(near, Waypoint{3.0, 1.0, 0, true, true}));
}

TEST_CASE("traffic: the goal's arrival is claimed for the move; a stop line's is not", "[traffic][arrival]") {
    Pathfinder pathfinder(under_traffic());
    REQUIRE(pathfinder.on_grant(grant(7, false, {{1.0, 1.0}})));
    auto processed = group(pathfinder, 1'000'000);
    REQUIRE(processed.size() == 1);
    REQUIRE(processed[0].state.arrival.has_value());
    CHECK(processed[0].state.arrival->request_id == 0);  // held at a stop line: not arrived

    REQUIRE(pathfinder.on_grant(grant(7, true, {{1.0, 1.0}})));
    processed = group(pathfinder, 1'010'000);
    REQUIRE(processed.size() == 1);
    CHECK(processed[0].state.arrival->request_id == 7);
    // Traffic's grant after the arrival (the goal alone) does not send it there again.
    CHECK_FALSE(pathfinder.on_grant(grant(7, true, {{1.0, 1.0}, {1.0, 1.0}})));
    CHECK(pathfinder.route().waypoints().empty());
}

TEST_CASE("traffic: GOTO and APPEND are refused with what to use; CANCEL stops until another move", "[traffic]") {
    Pathfinder pathfinder(under_traffic());
    const auto refused = pathfinder.on_command({route_action::go_to, 3.0, 3.0, 1});
    CHECK_FALSE(refused.outcome.accepted);
    CHECK_THAT(refused.outcome.message, Contains("driven by a traffic component") && Contains("diddy-ctl --robot NAME move"));
    CHECK_FALSE(pathfinder.on_command({route_action::append, 3.0, 3.0, 2}).outcome.accepted);

    REQUIRE(pathfinder.on_grant(grant(9, false, {{2.0, 1.0}, {3.0, 1.0}})));
    const auto cancelled = pathfinder.on_command({route_action::cancel, 0.0, 0.0, 3});
    CHECK(cancelled.outcome.accepted);
    CHECK(pathfinder.route().waypoints().empty());
    CHECK_FALSE(pathfinder.on_grant(grant(9, false, {{2.0, 1.0}, {3.0, 1.0}, {4.0, 1.0}})));  // move 9's: ignored
    CHECK(pathfinder.route().waypoints().empty());
    CHECK(pathfinder.on_grant(grant(10, false, {{2.0, 1.0}})));  // another move: driven
    CHECK(pathfinder.route().waypoints().size() == 1);
}

TEST_CASE("traffic: a grant with no points stops the robot where it is", "[traffic]") {
    Pathfinder pathfinder(under_traffic());
    REQUIRE(pathfinder.on_grant(grant(4, false, {{2.0, 1.0}, {3.0, 1.0}})));
    REQUIRE(pathfinder.on_grant(grant(0, false, {})));
    CHECK(pathfinder.route().waypoints().empty());
}

TEST_CASE("traffic: a lane corner survives a reload", "[traffic][saved state]") {
    Pathfinder original(under_traffic());
    REQUIRE(original.on_grant(grant(5, true, {{3.0, 1.0}, {3.0, 2.0}})));
    Pathfinder reloaded(under_traffic());
    REQUIRE(reloaded.restore(saved_state_from_json(to_json(original.save()))).empty());
    CHECK(reloaded.route().waypoints() == original.route().waypoints());
    CHECK(reloaded.route().waypoints().front().corner);
}

TEST_CASE("traffic: traffic = true without the robot's name is refused with the fix", "[traffic][config]") {
    const auto read = [](const char* text, const std::string& robot) {
        return settings_from_config(diddy::Config("r1-pathfinder", toml::parse(text)), robot).logic.traffic;
    };
    CHECK_THROWS_WITH(read("traffic = true\n", ""), Contains("traffic = true needs the robot's name") &&
                                                         Contains("robot = \"r1\""));
    CHECK(read("traffic = true\n", "r1"));
    CHECK_FALSE(read("", ""));
}
