// The navigator's arrival rules with the fused estimator: at the predicted stop point once the
// waypoint is no longer ahead, and `uncertain` when the position's spread is too wide to know.

#include "navigator.hpp"
#include "readings.hpp"
#include "pathfinder_config.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

using namespace diddy::pathfinder;

namespace {

const Arena arena{0.0, 0.0, 10.0, 10.0};
const Waypoint goal{2.5, 3.5};

Estimate moving(double x, double y, double bearing_deg, double velocity_mps) {
    return test::estimate_at(x, y, bearing_deg, velocity_mps);
}

Estimate with_sd(Estimate estimate, double sd_x, double sd_y) {
    Uncertainty uncertainty;
    uncertainty.xx_m2 = sd_x * sd_x;
    uncertainty.yy_m2 = sd_y * sd_y;
    estimate.uncertainty = uncertainty;
    return estimate;
}

Route route_to_goal() {
    Route route(arena, 100);
    REQUIRE(route.apply({route_action::append, goal.x, goal.y}).accepted);
    return route;
}

NavigationSettings predicting() {
    NavigationSettings settings;  // what pathfinder_config sets for the fused estimator:
    settings.stop_braking_mps2 = 0.04;  // the motor model's braking
    settings.aim_radius_m = 0.05;       // half the destination margin
    return settings;
}

}  // namespace

TEST_CASE("arrival: driving, it arrives where it would stop, once the waypoint is no longer ahead", "[navigator]") {
    const Navigator navigator(predicting());
    // Due north at 0.08 m/s towards (2.5, 3.5): it stops 0.08^2 / (2 * 0.04) = 0.08 m further on.
    CHECK_FALSE(navigator.at(moving(2.5, 3.30, 0.0, 0.08), goal));  // stops at 3.38: short of it
    CHECK_FALSE(navigator.at(moving(2.5, 3.40, 0.0, 0.08), goal));  // 3.48: the thesis would have arrived here
    CHECK(navigator.at(moving(2.5, 3.43, 0.0, 0.08), goal));        // 3.51: past it, 0.01 from it
    CHECK(navigator.at(moving(2.5, 3.46, 0.0, 0.08), goal));        // 3.54: 0.04 from it
    CHECK_FALSE(navigator.at(moving(2.5, 3.48, 0.0, 0.08), goal));  // 3.56: would stop beyond aim_radius_m
    // Slower, a shorter stop: 0.04 m/s stops 0.02 m on.
    CHECK_FALSE(navigator.at(moving(2.5, 3.47, 0.0, 0.04), goal));  // 3.49: still ahead
    CHECK(navigator.at(moving(2.5, 3.49, 0.0, 0.04), goal));        // 3.51
    // Passing beside it: 0.04 to the side is close enough, 0.06 is not (it drives again, from closer).
    CHECK(navigator.at(moving(2.54, 3.43, 0.0, 0.08), goal));
    CHECK_FALSE(navigator.at(moving(2.56, 3.43, 0.0, 0.08), goal));
    // Along its bearing, not along y: heading 30.96 degrees (the prototype run's).
    const double b = std::atan2(1.5, 2.5);  // bearing from north, radians: sin is the x share
    const double b_deg = b * 180.0 / std::numbers::pi;
    CHECK_FALSE(navigator.at(moving(2.5 - 0.09 * std::sin(b), 3.5 - 0.09 * std::cos(b), b_deg, 0.08), goal));  // 0.01 short
    CHECK(navigator.at(moving(2.5 - 0.07 * std::sin(b), 3.5 - 0.07 * std::cos(b), b_deg, 0.08), goal));  // 0.01 past

    // In a decision: not arrived keeps driving, arrived stops.
    Route route = route_to_goal();
    CHECK(navigator.decide(moving(2.5, 3.40, 0.0, 0.08), route).movement_state == MovementState::forward);
    CHECK(navigator.decide(moving(2.5, 3.40, 0.0, 0.08), route).reached.empty());
    const NavigationDecision arrived = navigator.decide(moving(2.5, 3.43, 0.0, 0.08), route);
    CHECK(arrived.movement_state == MovementState::stopped);
    REQUIRE(arrived.reached.size() == 1);
    CHECK(arrived.reached[0] == goal);
    CHECK_FALSE(route.destination().has_value());
}

TEST_CASE("arrival: without aim_radius_m (dead reckoning) inside the margin, as the thesis", "[navigator]") {
    const Navigator navigator{NavigationSettings{}};
    CHECK(navigator.at(moving(2.5, 3.41, 0.0, 0.08), goal));  // inside the margin, driving on
    CHECK_FALSE(navigator.at(moving(2.5, 3.39, 0.0, 0.08), goal));
    CHECK(navigator.at(moving(2.59, 3.59, 0.0, 0.0), goal));
    NavigationSettings braking_only;
    braking_only.stop_braking_mps2 = 0.04;  // no aim radius: the stop point is not used
    CHECK(Navigator(braking_only).at(moving(2.5, 3.41, 0.0, 0.08), goal));
}

TEST_CASE("arrival: a robot standing within aim_radius_m has arrived, ahead or not", "[navigator]") {
    const Navigator navigator(predicting());
    CHECK(navigator.at(moving(2.5, 3.46, 0.0, 0.0), goal));      // the waypoint ahead
    CHECK(navigator.at(moving(2.47, 3.47, 200.0, 0.0), goal));   // 0.042 from it
    CHECK(navigator.at(moving(2.5, 3.46, 0.0, 0.0009), goal));   // below moving_threshold_mps: standing
    CHECK_FALSE(navigator.at(moving(2.5, 3.46, 0.0, 0.0011), goal));  // moving: the waypoint is ahead
    CHECK_FALSE(navigator.at(moving(2.45, 3.45, 0.0, 0.0), goal));    // 0.071: inside the margin, not the radius
    Route route = route_to_goal();
    const NavigationDecision decision = navigator.decide(moving(2.47, 3.47, 200.0, 0.0), route);
    CHECK(decision.reached.size() == 1);
    CHECK(decision.movement_state == MovementState::stopped);
}

TEST_CASE("arrival: uncertain when arrival_sigmas standard deviations exceed the margin", "[navigator]") {
    const Navigator navigator(predicting());  // margin 0.10, 2 sigmas: sd up to 0.05
    const Estimate there = moving(2.48, 3.52, 0.0, 0.0);  // 0.028 from it
    SECTION("sure enough") {
        Route route = route_to_goal();
        const NavigationDecision decision = navigator.decide(with_sd(there, 0.049, 0.03), route);
        CHECK(decision.reached.size() == 1);
        CHECK_FALSE(decision.uncertain);
        CHECK(navigator.certain(with_sd(there, 0.049, 0.049)));
    }
    SECTION("x too wide: reached, but uncertain") {
        Route route = route_to_goal();
        const NavigationDecision decision = navigator.decide(with_sd(there, 0.051, 0.01), route);
        CHECK(decision.reached.size() == 1);
        CHECK(decision.uncertain);
        CHECK(decision.movement_state == MovementState::stopped);
    }
    SECTION("y too wide") {
        Route route = route_to_goal();
        CHECK(navigator.decide(with_sd(there, 0.01, 0.06), route).uncertain);
    }
    SECTION("not reached: nothing to be uncertain about") {
        Route route = route_to_goal();
        const NavigationDecision decision = navigator.decide(with_sd(moving(1.0, 1.0, 0.0, 0.0), 0.5, 0.5), route);
        CHECK(decision.reached.empty());
        CHECK_FALSE(decision.uncertain);
    }
    SECTION("arrival_sigmas from the settings") {
        NavigationSettings three = predicting();
        three.arrival_sigmas = 3.0;  // sd up to 0.0333
        const Navigator strict(three);
        CHECK_FALSE(strict.certain(with_sd(there, 0.04, 0.01)));
        CHECK(strict.certain(with_sd(there, 0.033, 0.033)));
        CHECK(navigator.certain(with_sd(there, 0.04, 0.01)));
    }
    SECTION("dead reckoning's estimate, without an uncertainty, is never uncertain") {
        Route route = route_to_goal();
        const NavigationDecision decision = navigator.decide(there, route);
        CHECK(decision.reached.size() == 1);
        CHECK_FALSE(decision.uncertain);
        CHECK(navigator.certain(there));
    }
}

TEST_CASE("arrival: of two waypoints reached at once, one uncertain makes the decision uncertain", "[navigator]") {
    const Navigator navigator(predicting());
    Route route(arena, 100);
    REQUIRE(route.apply({route_action::append, 2.5, 3.5}).accepted);
    REQUIRE(route.apply({route_action::append, 2.52, 3.52}).accepted);
    const NavigationDecision decision = navigator.decide(with_sd(moving(2.5, 3.5, 0.0, 0.0), 0.08, 0.08), route);
    CHECK(decision.reached.size() == 2);
    CHECK(decision.uncertain);
}

TEST_CASE("arrival: the component's config turns the stop point on for the fused estimator only", "[navigator]") {
    const auto logic = [](const std::string& text) {
        return settings_from_config(diddy::Config("pathfinder", toml::parse(text))).logic;
    };
    const PathfinderSettings fused = logic("estimator = \"fused\"\nmotor_braking_mps2 = 0.05\n");
    CHECK(fused.navigation.stop_braking_mps2 == 0.05);
    CHECK(fused.navigation.aim_radius_m == 0.05);  // half the 0.10 margin
    CHECK(logic("aim_radius_m = 0.03\n").navigation.aim_radius_m == 0.03);
    const PathfinderSettings reckoning = logic("estimator = \"dead_reckoning\"\n");
    CHECK(reckoning.navigation.stop_braking_mps2 == 0.0);
    CHECK(reckoning.navigation.aim_radius_m == 0.0);
}

TEST_CASE("passing: a via point it will pass within aim_radius_m is not re-aimed for, a corner is",
          "[navigator]") {
    const Navigator navigator(predicting());
    // Driving due east at 0.08 m/s, 0.03 m north of the line to a via point 0.30 m ahead: its
    // bearing is 5.7 degrees off, beyond bearing_margin_deg, but the robot passes 0.03 m beside.
    const Estimate driving = moving(2.0, 3.03, 90.0, 0.08);
    const auto route_through = [](bool corner) {
        Route route(arena, 100);
        REQUIRE(route.apply({route_action::append, 2.30, 3.0, 0, true, corner}).accepted);
        REQUIRE(route.apply({route_action::append, 4.0, 3.0}).accepted);
        return route;
    };
    Route via = route_through(false);
    const NavigationDecision passing = navigator.decide(driving, via, MovementState::forward);
    CHECK(passing.movement_state == MovementState::forward);
    CHECK(std::abs(*passing.bearing_error_deg) > 5.0);
    // A corner (a lane's turn under traffic) is reached as a goal is: it brakes to re-aim.
    Route corner = route_through(true);
    CHECK(navigator.decide(driving, corner, MovementState::forward).movement_state == MovementState::breaking);
    // 0.06 beside is beyond aim_radius_m; standing, or just out of a turn, it aims as before.
    Route wide = route_through(false);
    CHECK(navigator.decide(moving(2.0, 3.06, 90.0, 0.08), wide, MovementState::forward).movement_state ==
          MovementState::breaking);
    CHECK(navigator.decide(moving(2.0, 3.03, 90.0, 0.0), wide, MovementState::stopped).movement_state ==
          MovementState::rotate_right);
    // Without aim_radius_m (dead reckoning, the thesis's rule) every point is aimed at.
    Route thesis = route_through(false);
    CHECK(Navigator{NavigationSettings{}}.decide(driving, thesis, MovementState::forward).movement_state ==
          MovementState::breaking);
}
