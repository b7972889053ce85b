#include "dead_reckoning.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace diddy::pathfinder;

namespace {

constexpr int64_t second = 1'000'000;

StartPose at_origin_facing(double bearing_deg) {
    StartPose settings;
    settings.x = 0.0;
    settings.y = 0.0;
    settings.bearing_deg = bearing_deg;
    return settings;
}

Sample group(int64_t utime, std::optional<double> bearing, std::optional<double> acceleration) {
    return {utime, bearing, acceleration};
}

}  // namespace

TEST_CASE("estimator starts at start_x start_y facing start_bearing_deg", "[estimator]") {
    DeadReckoning estimator(StartPose{});
    CHECK(estimator.estimate().x == 1.0);
    CHECK(estimator.estimate().y == 1.0);
    CHECK(estimator.estimate().bearing_deg == 90.0);
    CHECK(estimator.estimate().velocity_mps == 0.0);
    CHECK_FALSE(estimator.last_utime().has_value());
}

TEST_CASE("estimator: the first group sets the bearing and does not move", "[estimator]") {
    DeadReckoning estimator(StartPose{});
    estimator.apply(group(5 * second, 30.0, 0.5));
    CHECK(estimator.estimate().bearing_deg == 30.0);
    CHECK(estimator.estimate().acceleration_mps2 == 0.5);
    CHECK(estimator.estimate().velocity_mps == 0.0);  // dt is 0 for the first group
    CHECK(estimator.estimate().x == 1.0);
    CHECK(estimator.estimate().y == 1.0);
    CHECK(estimator.last_utime() == 5 * second);
}

TEST_CASE("estimator: constant acceleration gives v = a t and s = a t^2 / 2", "[estimator]") {
    DeadReckoning estimator(at_origin_facing(90.0));
    const double acceleration = 0.01;
    for (int step = 0; step <= 100; ++step) {  // 10 s in steps of 0.1 s
        estimator.apply(group(step * 100'000, 90.0, acceleration));
    }
    CHECK(estimator.estimate().velocity_mps == Approx(0.1));
    CHECK(estimator.estimate().x == Approx(0.5));  // the trapezoid is exact for constant acceleration
    CHECK(estimator.estimate().y == Approx(0.0).margin(1e-12));
    CHECK(estimator.estimate().acceleration_mps2 == acceleration);
}

TEST_CASE("estimator: braking lowers the velocity and never below 0", "[estimator]") {
    DeadReckoning estimator(at_origin_facing(0.0));
    estimator.apply(group(0, 0.0, 0.02));
    estimator.apply(group(4 * second, 0.0, 0.02));  // 0.08 m/s
    REQUIRE(estimator.estimate().velocity_mps == Approx(0.08));

    double previous = estimator.estimate().velocity_mps;
    int64_t utime = 4 * second;
    for (int step = 0; step < 30; ++step) {  // 3 s of braking at -0.04: stopped after 2 s
        utime += 100'000;
        estimator.apply(group(utime, 0.0, -0.04));
        CHECK(estimator.estimate().velocity_mps <= previous);
        CHECK(estimator.estimate().velocity_mps >= 0.0);
        previous = estimator.estimate().velocity_mps;
    }
    CHECK(estimator.estimate().velocity_mps == 0.0);
    CHECK(estimator.estimate().acceleration_mps2 == -0.04);  // signed: the thesis's sqrt lost this

    const double y_stopped = estimator.estimate().y;
    estimator.apply(group(utime + second, 0.0, -0.04));
    CHECK(estimator.estimate().y == y_stopped);  // stopped, not reversing
    CHECK(estimator.estimate().velocity_mps == 0.0);
}

TEST_CASE("estimator: driven backwards (REVERSE) the velocity goes below 0, and braking from it stops at 0", "[estimator]") {
    DeadReckoning estimator(at_origin_facing(90.0));
    estimator.apply(group(0, 90.0, -0.02), /*reversing=*/true);
    estimator.apply(group(2 * second, 90.0, -0.02), /*reversing=*/true);  // -0.04 m/s
    CHECK(estimator.estimate().velocity_mps == Approx(-0.04));
    CHECK(estimator.estimate().x == Approx(-0.04));  // 2 s from rest at -0.02: -0.04 m, west
    // The engines off: braking (a positive acceleration) brings it to 0, not forward, even
    // where the last step's integral would overshoot.
    int64_t utime = 2 * second;
    for (int step = 0; step < 9; ++step) {
        utime += 100'000;
        estimator.apply(group(utime, 90.0, 0.04));
        CHECK(estimator.estimate().velocity_mps < 0.0);
    }
    utime += 150'000;
    estimator.apply(group(utime, 90.0, 0.04));  // -0.004 + 0.006
    CHECK(estimator.estimate().velocity_mps == 0.0);
    // Standing, the same acceleration forward drives it forward again.
    estimator.apply(group(utime + second, 90.0, 0.04));
    CHECK(estimator.estimate().velocity_mps > 0.0);
}

TEST_CASE("estimator: rotating in place changes the bearing and not the position", "[estimator]") {
    DeadReckoning estimator(StartPose{});
    int64_t utime = 0;
    for (double bearing = 90.0; bearing >= 30.0; bearing -= 2.3) {
        estimator.apply(group(utime, bearing, 0.0));
        utime += 100'000;
        CHECK(estimator.estimate().x == 1.0);
        CHECK(estimator.estimate().y == 1.0);
        CHECK(estimator.estimate().bearing_deg == Approx(bearing));
    }
}

TEST_CASE("estimator: position moves along the compass bearing", "[estimator]") {
    struct Case {
        double bearing;
        double dx;
        double dy;
    };
    // a = 1 for 1 s from rest: 0.5 m.
    const Case cases[] = {{0.0, 0.0, 0.5}, {90.0, 0.5, 0.0}, {180.0, 0.0, -0.5}, {270.0, -0.5, 0.0}};
    for (const Case& c : cases) {
        CAPTURE(c.bearing);
        DeadReckoning estimator(at_origin_facing(c.bearing));
        estimator.apply(group(0, c.bearing, 1.0));
        estimator.apply(group(second, c.bearing, 1.0));
        CHECK(estimator.estimate().x == Approx(c.dx).margin(1e-12));
        CHECK(estimator.estimate().y == Approx(c.dy).margin(1e-12));
        CHECK(estimator.estimate().velocity_mps == Approx(1.0));
    }
}

TEST_CASE("estimator: a group without a value keeps the last one", "[estimator]") {
    DeadReckoning estimator(at_origin_facing(0.0));
    estimator.apply(group(0, 45.0, 0.5));
    estimator.apply(group(second, std::nullopt, std::nullopt));  // keeps bearing 45, acceleration 0.5
    CHECK(estimator.estimate().bearing_deg == 45.0);
    CHECK(estimator.estimate().acceleration_mps2 == 0.5);
    CHECK(estimator.estimate().velocity_mps == Approx(0.5));
    const double d = 0.25;
    CHECK(estimator.estimate().x == Approx(d * std::sqrt(0.5)));
    CHECK(estimator.estimate().y == Approx(d * std::sqrt(0.5)));
}

TEST_CASE("estimator: bearings are wrapped into 0 up to 360", "[estimator]") {
    DeadReckoning estimator(StartPose{});
    estimator.apply(group(0, 370.0, std::nullopt));
    CHECK(estimator.estimate().bearing_deg == Approx(10.0));
    estimator.apply(group(1, -10.0, std::nullopt));
    CHECK(estimator.estimate().bearing_deg == Approx(350.0));
    estimator.apply(group(2, 360.0, std::nullopt));
    CHECK(estimator.estimate().bearing_deg == 0.0);
}

TEST_CASE("estimator: a repeated utime does not move the robot", "[estimator]") {
    DeadReckoning estimator(at_origin_facing(0.0));
    estimator.apply(group(0, 0.0, 1.0));
    estimator.apply(group(second, 0.0, 1.0));
    const Estimate before = estimator.estimate();
    estimator.apply(group(second, 0.0, 1.0));
    CHECK(estimator.estimate().y == before.y);
    CHECK(estimator.estimate().velocity_mps == before.velocity_mps);
}
