// The SDK's one bearing wrap (diddy/bearing.hpp), which the magnetometer, the pathfinder,
// the simulator and the calibrations all use: bearings, turns, in degrees and radians, the turn
// between two bearings and the angle a sequence of them turned.

#include <diddy/bearing.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <vector>

using diddy::TurnedAngle;
using diddy::turn_between_deg;
using diddy::wrap_bearing_deg;
using diddy::wrap_bearing_rad;
using diddy::wrap_turn_deg;
using diddy::wrap_turn_rad;

constexpr double kPi = std::numbers::pi;

TEST_CASE("bearings wrap into 0 up to 360", "[bearing]") {
    CHECK(wrap_bearing_deg(0.0) == 0.0);
    CHECK(wrap_bearing_deg(359.5) == 359.5);
    CHECK(wrap_bearing_deg(360.0) == 0.0);
    CHECK(wrap_bearing_deg(370.0) == Approx(10.0));
    CHECK(wrap_bearing_deg(-10.0) == Approx(350.0));
    CHECK(wrap_bearing_deg(-720.5) == Approx(359.5));
    // A hair below 0 must not round up to 360.
    const double tiny = wrap_bearing_deg(-1e-17);
    CHECK(tiny >= 0.0);
    CHECK(tiny < 360.0);
}

TEST_CASE("turns wrap into -180 exclusive up to 180 inclusive", "[bearing]") {
    CHECK(wrap_turn_deg(10.0) == Approx(10.0));
    CHECK(wrap_turn_deg(-10.0) == Approx(-10.0));
    CHECK(wrap_turn_deg(200.0) == Approx(-160.0));
    CHECK(wrap_turn_deg(-200.0) == Approx(160.0));
    CHECK(wrap_turn_deg(180.0) == Approx(180.0));
    CHECK(wrap_turn_deg(-180.0) == Approx(180.0));
    CHECK(wrap_turn_deg(10.0 - 350.0) == Approx(20.0));   // from 350 to 10: 20 to the right
    CHECK(wrap_turn_deg(350.0 - 10.0) == Approx(-20.0));  // from 10 to 350: 20 to the left
}

TEST_CASE("bearings of whole turns and negative angles land where a compass shows them", "[bearing]") {
    CHECK(wrap_bearing_deg(-90.0) == 270.0);
    CHECK(wrap_bearing_deg(725.0) == 5.0);
    CHECK(wrap_bearing_deg(-1e-17) == 0.0);  // not 360: the guard the magnetometer's own wrap lacked
}

TEST_CASE("a half turn is +180 whichever way it is given, unlike std::remainder", "[bearing]") {
    // std::remainder(x, 360) lies in [-180, 180] and rounds its ties to even: -180 stays -180
    // and 540 becomes -180. The SDK keeps one convention, (-180, 180].
    CHECK(wrap_turn_deg(-180.0) == 180.0);
    CHECK(wrap_turn_deg(540.0) == 180.0);
    CHECK(wrap_turn_deg(-540.0) == 180.0);
    CHECK(std::remainder(-180.0, 360.0) == -180.0);
    CHECK(wrap_turn_deg(-179.999) == Approx(-179.999));
    CHECK(wrap_turn_deg(180.001) == Approx(-179.999));
}

TEST_CASE("the turn between two bearings is the short way round", "[bearing]") {
    CHECK(turn_between_deg(350.0, 10.0) == Approx(20.0));
    CHECK(turn_between_deg(10.0, 350.0) == Approx(-20.0));
    CHECK(turn_between_deg(90.0, 90.0) == 0.0);
    CHECK(turn_between_deg(270.0, 90.0) == 180.0);  // a half turn, either way: +180
    CHECK(turn_between_deg(90.0, 270.0) == 180.0);
    CHECK(turn_between_deg(-170.0, 170.0) == Approx(-20.0));  // angles from atan2 as well
}

TEST_CASE("radians wrap like degrees: bearings in [0, 2 pi), turns in (-pi, pi]", "[bearing]") {
    CHECK(wrap_bearing_rad(-kPi / 2.0) == Approx(1.5 * kPi));
    CHECK(wrap_bearing_rad(2.0 * kPi) == 0.0);
    const double tiny = wrap_bearing_rad(-1e-17);
    CHECK(tiny >= 0.0);
    CHECK(tiny < 2.0 * kPi);
    CHECK(wrap_turn_rad(1.5 * kPi) == Approx(-0.5 * kPi));
    CHECK(wrap_turn_rad(-kPi) == Approx(kPi));
    CHECK(wrap_turn_rad(kPi) == Approx(kPi));
}

TEST_CASE("the angle a sequence of bearings turned counts every step the short way round", "[bearing]") {
    TurnedAngle turned;
    CHECK(turned.turned_deg() == 0.0);
    CHECK(turned.add(350.0) == 350.0);
    CHECK(turned.turned_deg() == 0.0);
    CHECK(turned.add(10.0) == Approx(370.0));
    CHECK(turned.add(30.0) == Approx(390.0));
    CHECK(turned.turned_deg() == Approx(40.0));
    CHECK(turned.add(340.0) == Approx(340.0));  // back 50 to the left
    CHECK(turned.turned_deg() == Approx(-10.0));
}

TEST_CASE("whole turns add up instead of wrapping to nothing", "[bearing]") {
    TurnedAngle left;
    TurnedAngle right;
    for (int step = 0; step <= 36 * 3; ++step) {
        left.add(wrap_bearing_deg(-10.0 * step));
        right.add(wrap_bearing_deg(10.0 * step));
    }
    CHECK(left.turned_deg() == Approx(-1080.0));
    CHECK(right.turned_deg() == Approx(1080.0));
}

TEST_CASE("a step of exactly half a turn counts as +180", "[bearing]") {
    TurnedAngle turned;
    turned.add(270.0);
    turned.add(90.0);  // -180 by std::remainder, +180 here
    CHECK(turned.turned_deg() == 180.0);
}

TEST_CASE("turn at a point: straight on 0, a right angle 90 either way, a reversal 180", "[bearing]") {
    CHECK(diddy::turn_at_deg(0, 0, 0, 1, 0, 2) == Approx(0.0).margin(1e-12));
    CHECK(diddy::turn_at_deg(0, 0, 0, 1, 1, 1) == Approx(90.0));   // north, then east
    CHECK(diddy::turn_at_deg(0, 0, 0, 1, -1, 1) == Approx(90.0));  // north, then west
    CHECK(diddy::turn_at_deg(0, 0, 0, 1, 0, 0) == Approx(180.0));
}

TEST_CASE("degrees and radians convert both ways", "[bearing]") {
    CHECK(diddy::radians(180.0) == Approx(std::numbers::pi));
    CHECK(diddy::radians(-90.0) == Approx(-std::numbers::pi / 2.0));
    CHECK(diddy::degrees(std::numbers::pi / 4.0) == Approx(45.0));
    CHECK(diddy::degrees(diddy::radians(123.4)) == Approx(123.4));
    static_assert(diddy::radians(0.0) == 0.0);  // usable in constant expressions
}
