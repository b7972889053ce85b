#include "kinematics.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <numbers>
#include <vector>

using namespace diddy::simulator;

namespace {

constexpr double dt = 0.01;  // the default step_ms = 10
const DynamicsParameters thesis;  // the defaults are the thesis's RobotConstants
const EnginePower forward{100, 100};
const EnginePower brake{0, 0};
const EnginePower rotate_left{-100, 100};
const EnginePower rotate_right{100, -100};

Pose run(Pose pose, EnginePower power, int steps) {
    for (int step = 0; step < steps; ++step) {
        pose = integrate(pose, power, thesis, dt);
    }
    return pose;
}

Pose at(double x, double y, double bearing, double velocity = 0.0) {
    Pose pose;
    pose.x_m = x;
    pose.y_m = y;
    pose.bearing_deg = bearing;
    pose.velocity_mps = velocity;
    return pose;
}

}  // namespace

TEST_CASE("the four thesis power patterns are recognised and anything else is a differential drive") {
    CHECK(classify(forward) == Motion::forward);
    CHECK(classify(brake) == Motion::brake);
    CHECK(classify(rotate_left) == Motion::rotate_left);
    CHECK(classify(rotate_right) == Motion::rotate_right);
    CHECK(classify({50, 100}) == Motion::differential);
    CHECK(classify({100, 99}) == Motion::differential);
}

TEST_CASE("forward accelerates at 0.01 m/s^2 and reaches top speed 0.08 m/s after 8 s and stays there") {
    Pose pose = at(1.0, 1.0, 90.0);
    pose = run(pose, forward, 400);
    CHECK(pose.velocity_mps == Approx(0.04).margin(1e-12));
    CHECK(pose.acceleration_mps2 == Approx(0.01).margin(1e-9));
    pose = run(pose, forward, 390);  // 7.9 s
    CHECK(pose.velocity_mps == Approx(0.079).margin(1e-12));
    CHECK(pose.velocity_mps < 0.08);
    pose = run(pose, forward, 10);  // 8.0 s
    CHECK(pose.velocity_mps == Approx(0.08).margin(1e-12));
    pose = run(pose, forward, 1);
    CHECK(pose.velocity_mps == 0.08);  // clamped at the top speed exactly
    for (int step = 0; step < 1000; ++step) {
        pose = integrate(pose, forward, thesis, dt);
        REQUIRE(pose.velocity_mps == 0.08);
        REQUIRE(pose.acceleration_mps2 == 0.0);
    }
}

TEST_CASE("braking slows from 0.08 m/s to 0 in 2 s at 0.04 m/s^2 and never reverses") {
    Pose pose = at(1.0, 1.0, 90.0, 0.08);
    pose = run(pose, brake, 100);
    CHECK(pose.velocity_mps == Approx(0.04).margin(1e-12));
    CHECK(pose.acceleration_mps2 == Approx(-0.04).margin(1e-9));
    pose = run(pose, brake, 99);  // 1.99 s
    CHECK(pose.velocity_mps > 0.0);
    CHECK(pose.velocity_mps == Approx(0.0004).margin(1e-12));
    pose = run(pose, brake, 1);  // 2.00 s
    CHECK(pose.velocity_mps == Approx(0.0).margin(1e-12));
    pose = run(pose, brake, 1);
    CHECK(pose.velocity_mps == 0.0);
    for (int step = 0; step < 500; ++step) {
        pose = integrate(pose, brake, thesis, dt);
        REQUIRE(pose.velocity_mps == 0.0);
    }
}

TEST_CASE("ROTATE_LEFT turns in place counter-clockwise so the bearing decreases by 23 deg per s") {
    Pose pose = run(at(1.0, 1.0, 90.0), rotate_left, 100);
    CHECK(pose.bearing_deg == Approx(67.0).margin(1e-9));
    CHECK(pose.angular_velocity_dps == -23.0);
    CHECK(pose.x_m == 1.0);
    CHECK(pose.y_m == 1.0);
    CHECK(pose.velocity_mps == 0.0);
}

TEST_CASE("ROTATE_LEFT wraps from 0 to 359.x and stays within 0 to 360") {
    Pose pose = integrate(at(0.0, 0.0, 0.1), rotate_left, thesis, dt);
    CHECK(pose.bearing_deg == Approx(359.87).margin(1e-9));
    pose = at(0.0, 0.0, 10.0);
    for (int step = 0; step < 100; ++step) {
        pose = integrate(pose, rotate_left, thesis, dt);
        REQUIRE(pose.bearing_deg >= 0.0);
        REQUIRE(pose.bearing_deg < 360.0);
    }
    CHECK(pose.bearing_deg == Approx(347.0).margin(1e-9));
}

TEST_CASE("ROTATE_RIGHT turns clockwise so the bearing increases and wraps past 360 to 0") {
    Pose pose = run(at(1.0, 1.0, 90.0), rotate_right, 100);
    CHECK(pose.bearing_deg == Approx(113.0).margin(1e-9));
    CHECK(pose.angular_velocity_dps == 23.0);
    pose = run(at(1.0, 1.0, 350.0), rotate_right, 100);
    CHECK(pose.bearing_deg == Approx(13.0).margin(1e-9));
}

TEST_CASE("while rotating the remaining forward speed brakes at the braking rate") {
    Pose pose = run(at(1.0, 1.0, 90.0, 0.08), rotate_left, 100);
    CHECK(pose.velocity_mps == Approx(0.04).margin(1e-12));
    CHECK(pose.bearing_deg == Approx(67.0).margin(1e-9));
    CHECK(pose.x_m > 1.0);  // it still rolled on while slowing down
    pose = run(pose, rotate_left, 150);
    CHECK(pose.velocity_mps == 0.0);
}

TEST_CASE("the position moves along the compass bearing") {
    struct Case {
        double bearing;
        double dx;
        double dy;
    };
    // One second at the top speed: 0.08 m along the bearing.
    const double d = 0.08;
    const double diagonal = 0.08 / std::sqrt(2.0);
    for (const Case& c : {Case{0.0, 0.0, d}, Case{90.0, d, 0.0}, Case{180.0, 0.0, -d}, Case{270.0, -d, 0.0},
                          Case{45.0, diagonal, diagonal}, Case{225.0, -diagonal, -diagonal}}) {
        INFO("bearing " << c.bearing);
        const Pose pose = run(at(1.0, 1.0, c.bearing, 0.08), forward, 100);
        CHECK(pose.x_m - 1.0 == Approx(c.dx).margin(1e-12));
        CHECK(pose.y_m - 1.0 == Approx(c.dy).margin(1e-12));
    }
}

TEST_CASE("from rest forward covers a*t^2/2 along the bearing") {
    const Pose pose = run(at(0.0, 0.0, 90.0), forward, 500);  // 5 s at 0.01 m/s^2
    CHECK(pose.x_m == Approx(0.5 * 0.01 * 25.0).margin(1e-9));
    CHECK(pose.y_m == Approx(0.0).margin(1e-15));
}

TEST_CASE("a differential-drive arc with the right wheel faster turns left and the left wheel faster turns right") {
    // Targets: left 0.04 m/s and right 0.08 m/s, turn rate 0.04 / 0.2 = 0.2 rad/s counter-clockwise.
    const double expected_dps = 0.2 * 180.0 / std::numbers::pi;
    Pose left_arc = run(at(1.0, 1.0, 90.0), {50, 100}, 100);
    CHECK(left_arc.angular_velocity_dps == Approx(-expected_dps));
    CHECK(left_arc.bearing_deg == Approx(90.0 - expected_dps).margin(1e-9));
    CHECK(left_arc.y_m > 1.0);  // facing east and turning left: it drifts north
    Pose right_arc = run(at(1.0, 1.0, 90.0), {100, 50}, 100);
    CHECK(right_arc.angular_velocity_dps == Approx(expected_dps));
    CHECK(right_arc.y_m < 1.0);
    // The speed heads for the mean of the wheels, 0.06 m/s.
    left_arc = run(left_arc, {50, 100}, 1000);
    CHECK(left_arc.velocity_mps == Approx(0.06).margin(1e-12));
}

TEST_CASE("a steady differential-drive arc stays on the circle of radius v over omega") {
    // 0.06 m/s at 0.2 rad/s: radius 0.3 m; facing east and turning left the centre is 0.3 m north.
    Pose pose = at(0.0, 0.0, 90.0, 0.06);
    for (int step = 0; step < 3142; ++step) {  // one full turn takes 2 pi / 0.2 = 31.4 s
        pose = integrate(pose, {50, 100}, thesis, dt);
        REQUIRE(std::hypot(pose.x_m - 0.0, pose.y_m - 0.3) == Approx(0.3).margin(1e-6));
    }
    CHECK(std::hypot(pose.x_m, pose.y_m) < 0.001);  // back where it started
}

TEST_CASE("a negative differential-drive power drives backwards only after braking to a stop") {
    Pose pose = at(0.0, 0.0, 0.0, 0.02);
    pose = integrate(pose, {-50, -50}, thesis, dt);
    CHECK(pose.velocity_mps == Approx(0.02 - 0.04 * dt).margin(1e-15));  // braking rate first
    int braking_steps = 1;
    while (pose.velocity_mps > 0.0) {
        pose = integrate(pose, {-50, -50}, thesis, dt);
        ++braking_steps;
        REQUIRE(pose.velocity_mps >= 0.0);  // stops at zero, not through it
    }
    CHECK(braking_steps >= 50);  // 0.02 m/s at 0.04 m/s^2: 0.5 s, give or take the rounding of one step
    CHECK(braking_steps <= 51);
    pose = integrate(pose, {-50, -50}, thesis, dt);
    CHECK(pose.velocity_mps == Approx(-0.01 * dt).margin(1e-15));  // then speeds up backwards
    pose = run(pose, {-50, -50}, 1000);
    CHECK(pose.velocity_mps == Approx(-0.04).margin(1e-12));
    CHECK(pose.y_m < 0.0);
}

TEST_CASE("engine powers outside -100 to 100 are clamped and flagged") {
    const ClampedPower over = clamp_power(150, -250);
    CHECK(over.power == EnginePower{100, -100});
    CHECK(over.clamped);
    const ClampedPower fits = clamp_power(100, -100);
    CHECK(fits.power == EnginePower{100, -100});
    CHECK_FALSE(fits.clamped);
    CHECK(clamp_power(0, 101).clamped);
}

TEST_CASE("the same inputs give bit-identical poses") {
    const std::vector<EnginePower> powers = {forward, forward, {30, 80}, rotate_left, brake, {100, -40}, rotate_right};
    auto trajectory = [&] {
        std::vector<Pose> poses;
        Pose pose = at(1.0, 1.0, 90.0);
        for (int step = 0; step < 7000; ++step) {
            pose = integrate(pose, powers[(step / 300) % powers.size()], thesis, dt);
            poses.push_back(pose);
        }
        return poses;
    };
    const auto first = trajectory();
    const auto second = trajectory();
    REQUIRE(first.size() == second.size());
    CHECK(std::memcmp(first.data(), second.data(), first.size() * sizeof(Pose)) == 0);
}
