#include "accelerometer_model.hpp"
#include "kinematics.hpp"

#include <catch2/catch.hpp>

#include <numbers>
#include <vector>

using namespace diddy::simulator;

namespace {

constexpr double dt = 0.01;
const DynamicsParameters thesis;

}  // namespace

TEST_CASE("an accelerometer at rest reads plus g up and nothing else") {
    const Eigen::Vector3d reading = body_acceleration_mps2(Pose{});
    CHECK(reading == Eigen::Vector3d(0.0, 0.0, standard_gravity_mps2));
    CHECK(standard_gravity_mps2 == 9.80665);
}

TEST_CASE("the accelerometer x is positive while speeding up and negative while braking") {
    Pose pose;
    pose = integrate(pose, {100, 100}, thesis, dt);
    CHECK(body_acceleration_mps2(pose).x() == Approx(0.01));
    pose.velocity_mps = 0.08;
    int braking_steps = 0;
    while (pose.velocity_mps > 0.0) {
        pose = integrate(pose, {0, 0}, thesis, dt);
        ++braking_steps;
        const double x = body_acceleration_mps2(pose).x();
        REQUIRE(x < 0.0);
        REQUIRE(x >= -0.04 - 1e-9);
    }
    CHECK(braking_steps >= 200);
    pose = integrate(pose, {0, 0}, thesis, dt);
    CHECK(body_acceleration_mps2(pose).x() == 0.0);  // stopped: no more deceleration
}

TEST_CASE("integrating the accelerometer x reproduces the velocity") {
    const std::vector<EnginePower> powers = {{100, 100}, {0, 0}, {-100, 100}, {100, 100},
                                             {40, 90}, {100, -100}, {0, 0}};
    Pose pose;
    double integrated_velocity = 0.0;
    for (int step = 0; step < 14000; ++step) {
        pose = integrate(pose, powers[(step / 900) % powers.size()], thesis, dt);
        integrated_velocity += body_acceleration_mps2(pose).x() * dt;
        REQUIRE(integrated_velocity == Approx(pose.velocity_mps).margin(1e-12));
    }
}

TEST_CASE("the accelerometer y is the centripetal acceleration and positive when turning left") {
    Pose pose;
    pose.bearing_deg = 90.0;
    pose.velocity_mps = 0.06;
    pose = integrate(pose, {50, 100}, thesis, dt);  // 0.2 rad/s counter-clockwise at 0.06 m/s
    CHECK(body_acceleration_mps2(pose).y() == Approx(0.06 * 0.2));
    pose = integrate(pose, {100, 50}, thesis, dt);
    CHECK(body_acceleration_mps2(pose).y() == Approx(-0.06 * 0.2));
    pose = integrate(pose, {100, 100}, thesis, dt);
    CHECK(body_acceleration_mps2(pose).y() == 0.0);
}
