// The fused estimator's motor model: the targets of a commanded power (the calibration's curves)
// and the acceleration towards them (the thesis's limits, a first-order lag near the target).

#include "motor_model.hpp"

#include <catch2/catch.hpp>

using namespace diddy::pathfinder;

namespace {

const MotorModel thesis{MotorModelSettings{}};  // 0.08 m/s and 23 deg/s at 100 %, 0.01 up, 0.04 down, 0.1 s

MotorModel calibrated() {
    MotorModelSettings settings;
    settings.speed_mps = {{50.0, 100.0}, {0.041, 0.0793}};
    settings.rotation_dps = {{50.0, 100.0}, {10.0, 22.7}};
    return MotorModel(settings);
}

}  // namespace

TEST_CASE("motor model: the thesis's four patterns", "[motor model]") {
    const MotorTargets forward = thesis.targets({100.0, 100.0});
    CHECK(forward.speed_mps == 0.08);
    CHECK(forward.turn_rate_dps == 0.0);
    const MotorTargets off = thesis.targets({0.0, 0.0});  // BREAKING and STOPPED
    CHECK(off.speed_mps == 0.0);
    CHECK(off.turn_rate_dps == 0.0);
    const MotorTargets left = thesis.targets({-100.0, 100.0});  // counter-clockwise: the bearing falls
    CHECK(left.speed_mps == 0.0);
    CHECK(left.turn_rate_dps == -23.0);
    const MotorTargets right = thesis.targets({100.0, -100.0});
    CHECK(right.speed_mps == 0.0);
    CHECK(right.turn_rate_dps == 23.0);
}

TEST_CASE("motor model: a scaled power follows the calibration's curves", "[motor model]") {
    const MotorModel model = calibrated();
    // Between the points linear, below the first through (0, 0), backwards the same speed negative.
    CHECK(model.targets({75.0, 75.0}).speed_mps == Approx(0.041 + 0.5 * (0.0793 - 0.041)).epsilon(1e-14));
    CHECK(model.targets({25.0, 25.0}).speed_mps == Approx(0.0205).epsilon(1e-14));
    CHECK(model.targets({-75.0, -75.0}).speed_mps == Approx(-0.06015).epsilon(1e-14));
    CHECK(model.targets({-50.0, 50.0}).turn_rate_dps == Approx(-10.0).epsilon(1e-14));
    CHECK(model.targets({80.0, -80.0}).turn_rate_dps == Approx(10.0 + 0.6 * 12.7).epsilon(1e-14));
    // (100, 50): 75 % common and 25 % differential.
    const MotorTargets mixed = model.targets({100.0, 50.0});
    CHECK(mixed.speed_mps == Approx(0.06015).epsilon(1e-14));
    CHECK(mixed.turn_rate_dps == Approx(5.0).epsilon(1e-14));
    // The thesis's single point scales in proportion.
    CHECK(thesis.targets({50.0, 50.0}).speed_mps == Approx(0.04).epsilon(1e-14));
}

TEST_CASE("motor model: speeding up at the acceleration, slowing down at the braking", "[motor model]") {
    const ModelAcceleration up = thesis.acceleration(0.0, 0.08);
    CHECK(up.mps2 == 0.01);
    CHECK(up.per_speed == 0.0);
    CHECK_FALSE(up.near_target);
    CHECK(thesis.acceleration(0.08, 0.0).mps2 == -0.04);
    CHECK(thesis.acceleration(0.05, 0.02).mps2 == -0.04);  // slowing, still forward
    CHECK(thesis.acceleration(0.0, -0.08).mps2 == -0.01);  // backwards is speeding up too
    CHECK(thesis.acceleration(-0.08, 0.0).mps2 == 0.04);   // and back to 0 is braking
    CHECK(thesis.acceleration(-0.02, 0.08).mps2 == 0.04);  // reversing the direction starts with braking
    CHECK_FALSE(thesis.acceleration(-0.02, 0.08).near_target);
}

TEST_CASE("motor model: within the lag band the acceleration is (target - v) / time constant", "[motor model]") {
    // Band: |target - v| below limit * time constant (0.001 up, 0.004 down).
    const ModelAcceleration near = thesis.acceleration(0.0795, 0.08);
    CHECK(near.mps2 == Approx(0.005).epsilon(1e-12));
    CHECK(near.per_speed == -10.0);
    CHECK(near.near_target);
    const ModelAcceleration stopping = thesis.acceleration(0.003, 0.0);  // 0.003 < 0.004 of braking
    CHECK(stopping.mps2 == Approx(-0.03).epsilon(1e-12));
    CHECK(stopping.near_target);
    CHECK_FALSE(thesis.acceleration(0.005, 0.0).near_target);  // 0.005 > 0.004: braking at the limit
    CHECK(thesis.acceleration(0.005, 0.0).mps2 == -0.04);
    CHECK_FALSE(thesis.acceleration(0.0785, 0.08).near_target);  // 0.0015 > 0.001: speeding at the limit
    CHECK(thesis.acceleration(0.08, 0.08).mps2 == 0.0);

    // Continuous at the band's edge, and per_speed is the derivative inside it and 0 outside.
    CHECK(thesis.acceleration(0.08 - 0.00100001, 0.08).mps2 == 0.01);
    CHECK(thesis.acceleration(0.08 - 0.00099999, 0.08).mps2 == Approx(0.01).epsilon(1e-4));
    const double e = 1e-7;
    for (const double v : {0.0795, 0.0799, 0.0802, 0.001, 0.05}) {
        CAPTURE(v);
        const double target = v < 0.01 ? 0.0 : 0.08;
        const double numeric = (thesis.acceleration(v + e, target).mps2 - thesis.acceleration(v - e, target).mps2) / (2 * e);
        CHECK(thesis.acceleration(v, target).per_speed == Approx(numeric).margin(1e-6));
    }
    // The time constant is the settings'.
    MotorModelSettings slow;
    slow.time_constant_s = 0.2;
    CHECK(MotorModel(slow).acceleration(0.0795, 0.08).mps2 == Approx(0.0025).epsilon(1e-12));
    CHECK(MotorModel(slow).acceleration(0.0795, 0.08).per_speed == -5.0);
}
