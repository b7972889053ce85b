// The thesis's prototype run (8.2.1) in closed loop: the pathfinder drives a simple
// kinematic robot with the thesis's constants, through perfect sensors.

#include "pathfinder.hpp"
#include "readings.hpp"

#include <catch2/catch.hpp>
#include <diddy/bearing.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

using namespace diddy::pathfinder;

namespace {

// RobotConstants (thesis Figure 8.18).
constexpr double rotation_dps = 23.0;
constexpr double acceleration_mps2 = 0.01;
constexpr double braking_mps2 = -0.04;
constexpr double top_speed_mps = 0.08;

struct TrueRobot {
    double x = 1.0;
    double y = 1.0;
    double bearing_deg = 90.0;
    double velocity_mps = 0.0;
    double last_acceleration_mps2 = 0.0;  // over the last step: what the accelerometer reports

    void step(MovementState state, double dt_s) {
        double velocity_after = 0.0;
        if (state == MovementState::forward) {
            velocity_after = std::min(top_speed_mps, velocity_mps + acceleration_mps2 * dt_s);
        } else {
            velocity_after = std::max(0.0, velocity_mps + braking_mps2 * dt_s);
        }
        if (state == MovementState::rotate_left) bearing_deg -= rotation_dps * dt_s;
        if (state == MovementState::rotate_right) bearing_deg += rotation_dps * dt_s;
        bearing_deg = diddy::wrap_bearing_deg(bearing_deg);
        const double distance = (velocity_mps + velocity_after) / 2.0 * dt_s;
        const double rad = bearing_deg * std::numbers::pi / 180.0;
        x += distance * std::sin(rad);
        y += distance * std::cos(rad);
        last_acceleration_mps2 = (velocity_after - velocity_mps) / dt_s;
        velocity_mps = velocity_after;
    }
};

PhysicalState sense(Pathfinder& pathfinder, const TrueRobot& robot, int64_t utime) {
    pathfinder.on_measurement(test::accelerometer(utime, robot.last_acceleration_mps2), utime);
    const MeasurementOutcome outcome = pathfinder.on_measurement(test::magnetometer(utime, robot.bearing_deg), utime);
    REQUIRE(outcome.rejection.empty());
    REQUIRE(outcome.processed.size() == 1);
    return outcome.processed[0].state;
}

}  // namespace

TEST_CASE("prototype run: from (1 1) facing east to (2.5 3.5) turning left first", "[prototype]") {
    Pathfinder pathfinder(PathfinderSettings{});
    REQUIRE(pathfinder.on_command({route_action::go_to, 2.5, 3.5}).outcome.accepted);
    TrueRobot robot;
    constexpr int64_t step_us = 100'000;
    int64_t utime = 0;

    PhysicalState state = sense(pathfinder, robot, utime);
    CHECK(state.movement_state == MovementState::rotate_left);

    bool drove_forward = false;
    bool finished = false;
    int steps = 0;
    for (; steps < 3000 && !finished; ++steps) {
        const double bearing_before = robot.bearing_deg;
        robot.step(state.movement_state, step_us / 1e6);
        if (state.movement_state == MovementState::rotate_left && bearing_before > 40.0) {
            CHECK(robot.bearing_deg < bearing_before);  // left lowers the compass bearing
        }
        utime += step_us;
        state = sense(pathfinder, robot, utime);
        drove_forward = drove_forward || state.movement_state == MovementState::forward;
        finished = !state.destination && state.movement_state == MovementState::stopped && robot.velocity_mps == 0.0;
    }
    INFO("steps " << steps << ", robot at (" << robot.x << ", " << robot.y << ") bearing " << robot.bearing_deg);
    REQUIRE(finished);
    CHECK(drove_forward);
    // With perfect sensors the estimate follows the robot.
    CHECK(state.estimate.x == Approx(robot.x).margin(1e-6));
    CHECK(state.estimate.y == Approx(robot.y).margin(1e-6));
    // It stops within the destination margin, braking included.
    CHECK(std::abs(robot.x - 2.5) <= 0.10);
    CHECK(std::abs(robot.y - 3.5) <= 0.10);
    CHECK(steps < 1200);  // ~3 m at 0.08 m/s plus turns: well under 2 minutes
}
