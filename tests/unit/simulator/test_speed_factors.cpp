// Each side's speed factor in the kinematics: a robot whose sides differ curves when driving
// forward, turns at their mean rate in place, and with (1, 1) is the thesis's robot bit for bit.

#include "kinematics.hpp"
#include "simulated_robot.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <numbers>

using namespace diddy::simulator;

namespace {

constexpr double dt = 0.01;
const DynamicsParameters thesis;
constexpr double degrees_per_radian = 180.0 / std::numbers::pi;

Pose run(Pose pose, EnginePower power, int steps, SpeedFactors factors) {
    for (int step = 0; step < steps; ++step) pose = integrate(pose, power, thesis, dt, factors);
    return pose;
}

Pose facing(double bearing, double velocity = 0.0) {
    Pose pose;
    pose.x_m = 1.0;
    pose.y_m = 1.0;
    pose.bearing_deg = bearing;
    pose.velocity_mps = velocity;
    return pose;
}

}  // namespace

TEST_CASE("speed factors (1, 1) give bit-identical poses to no factors") {
    for (const EnginePower power : {EnginePower{100, 100}, EnginePower{0, 0}, EnginePower{-100, 100},
                                    EnginePower{100, -100}, EnginePower{40, 90}, EnginePower{-70, -20}}) {
        Pose with = facing(359.0, -0.03);
        Pose without = with;
        for (int step = 0; step < 1500; ++step) {
            with = integrate(with, power, thesis, dt, SpeedFactors{1.0, 1.0});
            without = integrate(without, power, thesis, dt);
            REQUIRE(std::memcmp(&with, &without, sizeof(Pose)) == 0);
        }
    }
}

TEST_CASE("forward with the left side faster curves right: the compass bearing grows") {
    const SpeedFactors left_faster{1.02, 0.98};
    Pose pose = run(facing(90.0, 0.08), {100, 100}, 1000, left_faster);
    CHECK(pose.velocity_mps == Approx(0.08));  // the mean factor is 1
    // At the top speed: (fL - fR) * top / track rad/s, clockwise.
    CHECK(pose.angular_velocity_dps == Approx(0.04 * 0.08 / 0.2 * degrees_per_radian));
    CHECK(pose.bearing_deg == Approx(90.0 + 10.0 * 0.04 * 0.08 / 0.2 * degrees_per_radian));
    CHECK(pose.y_m < 1.0);  // facing east and turning right: south of the line

    const Pose other_way = run(facing(90.0, 0.08), {100, 100}, 1000, SpeedFactors{0.98, 1.02});
    CHECK(other_way.bearing_deg == Approx(90.0 - 10.0 * 0.04 * 0.08 / 0.2 * degrees_per_radian));
    CHECK(other_way.y_m > 1.0);
}

TEST_CASE("the forward drift follows the speed, so the robot does not turn as it starts") {
    const SpeedFactors left_faster{1.02, 0.98};
    const Pose first = integrate(facing(90.0), {100, 100}, thesis, dt, left_faster);
    const double mean_speed = first.velocity_mps / 2.0;  // from rest
    CHECK(first.angular_velocity_dps == Approx(0.04 * mean_speed / 0.2 * degrees_per_radian));
    CHECK(first.angular_velocity_dps < 0.001);
    // Unequal factors with an unequal mean: the speed scales, the drift at top speed is as above.
    const Pose fast = run(facing(0.0, 0.0), {100, 100}, 2000, SpeedFactors{1.06, 1.02});
    CHECK(fast.velocity_mps == Approx(0.08 * 1.04));
    CHECK(fast.angular_velocity_dps == Approx(0.04 * 0.08 / 0.2 * degrees_per_radian));
}

TEST_CASE("turning in place goes at the rotation rate times the mean factor") {
    const Pose left = integrate(facing(90.0), {-100, 100}, thesis, dt, SpeedFactors{0.9, 0.95});
    CHECK(left.angular_velocity_dps == Approx(-23.0 * 0.925));
    const Pose right = run(facing(90.0), {100, -100}, 100, SpeedFactors{1.1, 1.1});
    CHECK(right.angular_velocity_dps == Approx(23.0 * 1.1));
    CHECK(right.bearing_deg == Approx(90.0 + 23.0 * 1.1));
}

TEST_CASE("a differential drive scales each side's speed by its factor") {
    // Half power on the left side, full on the right, the right side half as strong: straight on.
    const Pose straight = run(facing(0.0, 0.04), {50, 100}, 500, SpeedFactors{1.0, 0.5});
    CHECK(straight.angular_velocity_dps == 0.0);
    CHECK(straight.velocity_mps == Approx(0.04));
    CHECK(straight.bearing_deg == 0.0);
    const Pose arc = integrate(facing(0.0, 0.06), {40, 90}, thesis, dt, SpeedFactors{1.1, 0.9});
    const double left = 0.4 * 0.08 * 1.1, right = 0.9 * 0.08 * 0.9;
    CHECK(arc.angular_velocity_dps == Approx(-(right - left) / 0.2 * degrees_per_radian));
}

TEST_CASE("the simulated robot drives with its run's speed factors") {
    SimulatorSettings settings;
    settings.sensors.motor_speed_factors = SpeedFactors{1.02, 0.98};
    SimulatedRobot robot(settings);
    robot.set_power({100, 100});
    Pose pose = robot.pose();
    for (int step = 0; step < 1000; ++step) {
        robot.advance();
        pose = integrate(pose, {100, 100}, thesis, dt, SpeedFactors{1.02, 0.98});
        REQUIRE(std::memcmp(&pose, &robot.pose(), sizeof(Pose)) == 0);
    }
    CHECK(robot.pose().bearing_deg > 90.0);
}
