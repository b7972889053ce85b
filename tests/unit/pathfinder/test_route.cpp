#include "route.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace diddy::pathfinder;
using Catch::Matchers::Contains;

namespace {

const Arena arena{0.0, 0.0, 10.0, 10.0};
constexpr double not_a_number = std::numeric_limits<double>::quiet_NaN();
constexpr double infinity = std::numeric_limits<double>::infinity();

std::vector<Waypoint> waypoints_of(const Route& route) { return {route.waypoints().begin(), route.waypoints().end()}; }

}  // namespace

TEST_CASE("route: GOTO replaces the route", "[route]") {
    Route route(arena, 100);
    REQUIRE(route.apply({route_action::append, 1, 2}).accepted);
    REQUIRE(route.apply({route_action::append, 3, 4}).accepted);
    const CommandOutcome outcome = route.apply({route_action::go_to, 2.5, 3.5});
    CHECK(outcome.accepted);
    CHECK_THAT(outcome.message, Contains("GOTO (2.5, 3.5) accepted"));
    CHECK(waypoints_of(route) == std::vector<Waypoint>{{2.5, 3.5}});
    CHECK(*route.destination() == Waypoint{2.5, 3.5});
}

TEST_CASE("route: APPEND queues and becomes the destination of an empty route", "[route]") {
    Route route(arena, 100);
    CHECK_FALSE(route.destination().has_value());
    REQUIRE(route.apply({route_action::append, 1, 2}).accepted);
    CHECK(*route.destination() == Waypoint{1, 2});
    REQUIRE(route.apply({route_action::append, 3, 4}).accepted);
    CHECK(*route.destination() == Waypoint{1, 2});
    CHECK(waypoints_of(route) == std::vector<Waypoint>{{1, 2}, {3, 4}});
    route.pop_destination();
    CHECK(*route.destination() == Waypoint{3, 4});
    route.pop_destination();
    CHECK_FALSE(route.destination().has_value());
    route.pop_destination();  // harmless on an empty route
    CHECK(route.waypoints().empty());
}

TEST_CASE("route: CANCEL clears the route", "[route]") {
    Route route(arena, 100);
    REQUIRE(route.apply({route_action::append, 1, 2}).accepted);
    REQUIRE(route.apply({route_action::append, 3, 4}).accepted);
    const CommandOutcome outcome = route.apply({route_action::cancel, not_a_number, not_a_number});  // x and y are ignored
    CHECK(outcome.accepted);
    CHECK_THAT(outcome.message, Contains("2 waypoints"));
    CHECK(route.waypoints().empty());
    CHECK(route.apply({route_action::cancel, 0, 0}).accepted);  // cancelling nothing is fine
}

TEST_CASE("route: a NaN or infinite destination is refused and the route kept", "[route]") {
    const double bad[][2] = {{not_a_number, 5}, {5, not_a_number}, {infinity, 5}, {5, -infinity}};
    for (int action : {route_action::go_to, route_action::append}) {
        for (const auto& point : bad) {
            CAPTURE(action, point[0], point[1]);
            Route route(arena, 100);
            REQUIRE(route.apply({route_action::append, 1, 2}).accepted);
            const CommandOutcome outcome = route.apply({action, point[0], point[1]});
            CHECK_FALSE(outcome.accepted);
            CHECK_THAT(outcome.message, Contains("refused"));
            CHECK_THAT(outcome.message, Contains(std::isnan(point[0]) || std::isnan(point[1]) ? "nan" : "inf"));
            CHECK_THAT(outcome.message, Contains("route kept"));
            CHECK(waypoints_of(route) == std::vector<Waypoint>{{1, 2}});
        }
    }
}

TEST_CASE("route: a destination outside the arena is refused naming the value and the arena", "[route]") {
    const double outside[][2] = {{-0.01, 5}, {10.01, 5}, {5, -1}, {5, 12.5}};
    for (int action : {route_action::go_to, route_action::append}) {
        for (const auto& point : outside) {
            CAPTURE(action, point[0], point[1]);
            Route route(arena, 100);
            REQUIRE(route.apply({route_action::append, 1, 2}).accepted);
            const CommandOutcome outcome = route.apply({action, point[0], point[1]});
            CHECK_FALSE(outcome.accepted);
            CHECK_THAT(outcome.message, Contains("outside the arena x [0, 10] y [0, 10]"));
            CHECK(waypoints_of(route) == std::vector<Waypoint>{{1, 2}});
        }
    }
    Route route(arena, 100);
    CHECK_THAT(route.apply({route_action::go_to, 12.5, 3}).message, Contains("(12.5, 3)"));
}

TEST_CASE("route: the arena's edges are inside", "[route]") {
    Route route(arena, 100);
    CHECK(route.apply({route_action::append, 0, 0}).accepted);
    CHECK(route.apply({route_action::append, 10, 10}).accepted);
    CHECK(route.apply({route_action::append, 0, 10}).accepted);
    CHECK(route.waypoints().size() == 3);
}

TEST_CASE("route: the arena comes from the settings", "[route]") {
    Route route(Arena{-5, -5, 5, 5}, 100);
    CHECK(route.apply({route_action::go_to, -4, -4}).accepted);
    CHECK_FALSE(route.apply({route_action::go_to, 6, 0}).accepted);
    CHECK(*route.destination() == Waypoint{-4, -4});
}

TEST_CASE("route: an unknown action is refused and the route kept", "[route]") {
    Route route(arena, 100);
    REQUIRE(route.apply({route_action::append, 1, 2}).accepted);
    for (int action : {0, 4, -1, 127}) {
        const CommandOutcome outcome = route.apply({action, 3, 4});
        CHECK_FALSE(outcome.accepted);
        CHECK_THAT(outcome.message, Contains("unknown action " + std::to_string(action)));
    }
    CHECK(waypoints_of(route) == std::vector<Waypoint>{{1, 2}});
}

TEST_CASE("route: APPEND to a full route is refused", "[route]") {
    Route route(arena, 2);
    REQUIRE(route.apply({route_action::append, 1, 1}).accepted);
    REQUIRE(route.apply({route_action::append, 2, 2}).accepted);
    const CommandOutcome outcome = route.apply({route_action::append, 3, 3});
    CHECK_FALSE(outcome.accepted);
    CHECK_THAT(outcome.message, Contains("full"));
    CHECK(route.waypoints().size() == 2);
    CHECK(route.apply({route_action::go_to, 3, 3}).accepted);  // GOTO replaces, so it always fits
    CHECK(route.waypoints().size() == 1);
}
