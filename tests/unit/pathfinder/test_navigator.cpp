#include "navigator.hpp"
#include "readings.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace diddy::pathfinder;

namespace {

const Arena arena{0.0, 0.0, 10.0, 10.0};

using test::estimate_at;
Estimate at(double x, double y, double bearing_deg, double velocity_mps = 0.0) {
    return estimate_at(x, y, bearing_deg, velocity_mps);
}

Route route_to(std::initializer_list<Waypoint> waypoints) {
    Route route(arena, 100);
    for (const Waypoint& waypoint : waypoints) {
        REQUIRE(route.apply({route_action::append, waypoint.x, waypoint.y}).accepted);
    }
    return route;
}

const Navigator navigator{NavigationSettings{}};

}  // namespace

TEST_CASE("navigator: no destination and still -> STOPPED", "[navigator]") {
    Route route = route_to({});
    CHECK(navigator.decide(at(1, 1, 90, 0.0), route).movement_state == MovementState::stopped);
    CHECK(navigator.decide(at(1, 1, 90, 0.0005), route).movement_state == MovementState::stopped);
}

TEST_CASE("navigator: no destination and moving -> BREAKING", "[navigator]") {
    Route route = route_to({});
    CHECK(navigator.decide(at(1, 1, 90, 0.05), route).movement_state == MovementState::breaking);
}

TEST_CASE("navigator: moving backwards (a back-off) is moving: BREAKING, not a turn", "[navigator]") {
    Route none = route_to({});
    CHECK(navigator.decide(at(1, 1, 90, -0.05), none).movement_state == MovementState::breaking);
    Route north = route_to({{1.0, 3.0}});
    CHECK(navigator.decide(at(1, 1, 90, -0.05), north).movement_state == MovementState::breaking);
    CHECK(navigator.decide(at(1, 1, 90, 0.0), north).movement_state == MovementState::rotate_left);
}

TEST_CASE("navigator: at the last waypoint -> STOPPED and no destination", "[navigator]") {
    Route route = route_to({{2.5, 3.5}});
    const NavigationDecision decision = navigator.decide(at(2.45, 3.58, 30, 0.08), route);
    CHECK(decision.movement_state == MovementState::stopped);
    REQUIRE(decision.reached.size() == 1);
    CHECK(decision.reached[0] == Waypoint{2.5, 3.5});
    CHECK_FALSE(route.destination().has_value());
}

TEST_CASE("navigator: at a waypoint with a next one -> heads for the next", "[navigator]") {
    Route route = route_to({{2.0, 2.0}, {2.0, 5.0}});
    // At (2, 2) facing north: the next waypoint is straight ahead.
    const NavigationDecision decision = navigator.decide(at(2.05, 1.95, 0.0, 0.0), route);
    CHECK(decision.movement_state == MovementState::forward);
    REQUIRE(decision.reached.size() == 1);
    CHECK(decision.reached[0] == Waypoint{2.0, 2.0});
    REQUIRE(route.destination().has_value());
    CHECK(*route.destination() == Waypoint{2.0, 5.0});
}

TEST_CASE("navigator: at a waypoint whose next one is also reached drops both", "[navigator]") {
    Route route = route_to({{2.0, 2.0}, {2.05, 2.05}, {8.0, 2.0}});
    // Facing west, the last waypoint is behind: stopped, so it rotates.
    const NavigationDecision decision = navigator.decide(at(2.0, 2.0, 270.0, 0.0), route);
    CHECK(decision.reached.size() == 2);
    REQUIRE(route.destination().has_value());
    CHECK(*route.destination() == Waypoint{8.0, 2.0});
    CHECK(decision.movement_state == MovementState::rotate_right);  // +180 is not < 0
}

TEST_CASE("navigator: the destination margin holds in x and in y", "[navigator]") {
    Route route = route_to({{5.0, 5.0}});
    CHECK(navigator.at(at(5.09, 4.91, 0), Waypoint{5.0, 5.0}));
    CHECK_FALSE(navigator.at(at(5.11, 5.0, 0), Waypoint{5.0, 5.0}));
    CHECK_FALSE(navigator.at(at(5.0, 4.89, 0), Waypoint{5.0, 5.0}));
    // Just outside in x: not arrived, so it keeps driving.
    CHECK(navigator.decide(at(4.85, 5.0, 90.0, 0.08), route).movement_state == MovementState::forward);
    CHECK(route.destination().has_value());
}

TEST_CASE("navigator: on course -> FORWARD", "[navigator]") {
    Route route = route_to({{5.0, 9.0}});
    // Optimal bearing 0 (due north).
    CHECK(navigator.decide(at(5.0, 1.0, 0.0, 0.0), route).movement_state == MovementState::forward);
    CHECK(navigator.decide(at(5.0, 1.0, 4.9, 0.05), route).movement_state == MovementState::forward);
    CHECK(navigator.decide(at(5.0, 1.0, 355.1, 0.05), route).movement_state == MovementState::forward);
    const NavigationDecision decision = navigator.decide(at(5.0, 1.0, 3.0), route);
    REQUIRE(decision.bearing_error_deg.has_value());
    CHECK(*decision.bearing_error_deg == Approx(-3.0));
}

TEST_CASE("navigator: off course while moving -> BREAKING", "[navigator]") {
    Route route = route_to({{5.0, 9.0}});
    CHECK(navigator.decide(at(5.0, 1.0, 5.1, 0.05), route).movement_state == MovementState::breaking);
    CHECK(navigator.decide(at(5.0, 1.0, 180.0, 0.002), route).movement_state == MovementState::breaking);
}

TEST_CASE("navigator: off course and still -> rotate the shorter way", "[navigator]") {
    Route route = route_to({{5.0, 9.0}});  // optimal bearing 0
    CHECK(navigator.decide(at(5.0, 1.0, 30.0), route).movement_state == MovementState::rotate_left);
    CHECK(navigator.decide(at(5.0, 1.0, 330.0), route).movement_state == MovementState::rotate_right);
    CHECK(navigator.decide(at(5.0, 1.0, 179.0), route).movement_state == MovementState::rotate_left);
    CHECK(navigator.decide(at(5.0, 1.0, 181.0), route).movement_state == MovementState::rotate_right);
    // Slower than moving_threshold_mps counts as still.
    CHECK(navigator.decide(at(5.0, 1.0, 30.0, 0.0009), route).movement_state == MovementState::rotate_left);
}

TEST_CASE("navigator: from 350 to a target at 10 rotates right across north", "[navigator]") {
    // From (5, 5), a point 10 degrees east of north.
    const double rad = 10.0 * 3.14159265358979323846 / 180.0;
    Route route = route_to({{5.0 + 3.0 * std::sin(rad), 5.0 + 3.0 * std::cos(rad)}});
    const NavigationDecision decision = navigator.decide(at(5.0, 5.0, 350.0), route);
    CHECK(decision.movement_state == MovementState::rotate_right);
    REQUIRE(decision.bearing_error_deg.has_value());
    CHECK(*decision.bearing_error_deg == Approx(20.0));
}

TEST_CASE("navigator: from 10 to a target at 350 rotates left across north", "[navigator]") {
    const double rad = 350.0 * 3.14159265358979323846 / 180.0;
    Route route = route_to({{5.0 + 3.0 * std::sin(rad), 5.0 + 3.0 * std::cos(rad)}});
    const NavigationDecision decision = navigator.decide(at(5.0, 5.0, 10.0), route);
    CHECK(decision.movement_state == MovementState::rotate_left);
    REQUIRE(decision.bearing_error_deg.has_value());
    CHECK(*decision.bearing_error_deg == Approx(-20.0));
}

TEST_CASE("navigator: the prototype run's first decision is ROTATE_LEFT", "[navigator]") {
    // Thesis 8.2.1: start (1, 1) facing east, destination (2.5, 3.5).
    Route route = route_to({{2.5, 3.5}});
    const NavigationDecision decision = navigator.decide(at(1.0, 1.0, 90.0, 0.0), route);
    CHECK(decision.movement_state == MovementState::rotate_left);
    REQUIRE(decision.optimal_bearing_deg.has_value());
    CHECK(*decision.optimal_bearing_deg == Approx(30.96375653));
    CHECK(*decision.bearing_error_deg == Approx(30.96375653 - 90.0));
}

TEST_CASE("navigator: margins come from the settings", "[navigator]") {
    NavigationSettings settings;
    settings.destination_margin_m = 0.5;
    settings.bearing_margin_deg = 20.0;
    const Navigator loose(settings);
    Route route = route_to({{5.0, 9.0}});
    CHECK(loose.decide(at(5.0, 1.0, 15.0), route).movement_state == MovementState::forward);
    CHECK(loose.at(at(5.4, 8.6, 0.0), Waypoint{5.0, 9.0}));
}

TEST_CASE("navigator: once rotating it turns on to within the aim margin", "[navigator]") {
    // Destination due north; the robot faces 3 degrees east of it.
    Route route = route_to({{5.0, 9.0}});
    const Estimate three_off = at(5.0, 1.0, 3.0);
    // Driving, 3 degrees is within the 5 degree bearing margin: on course.
    CHECK(navigator.decide(three_off, route, MovementState::forward).movement_state == MovementState::forward);
    CHECK(navigator.decide(three_off, route, MovementState::stopped).movement_state == MovementState::forward);
    // Rotating, it turns on until within the 1 degree aim margin.
    CHECK(navigator.decide(three_off, route, MovementState::rotate_left).movement_state == MovementState::rotate_left);
    CHECK(navigator.decide(at(5.0, 1.0, 0.8), route, MovementState::rotate_left).movement_state ==
          MovementState::forward);
}

TEST_CASE("navigator: an aim margin equal to the bearing margin is the thesis's behaviour", "[navigator]") {
    NavigationSettings thesis;
    thesis.aim_margin_deg = thesis.bearing_margin_deg;
    const Navigator navigator_as_in_thesis(thesis);
    Route route = route_to({{5.0, 9.0}});
    CHECK(navigator_as_in_thesis.decide(at(5.0, 1.0, 4.9), route, MovementState::rotate_left).movement_state ==
          MovementState::forward);
}
