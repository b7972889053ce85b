#include "kinematics.hpp"

#include <diddy/bearing.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace diddy::simulator {
namespace {

constexpr double degrees_per_radian = 180.0 / std::numbers::pi;

// The unit vector of a compass bearing in the world frame (east, north).
Eigen::Vector2d heading(double bearing_deg) {
    const double bearing = bearing_deg / degrees_per_radian;
    return {std::sin(bearing), std::cos(bearing)};
}

struct StepTargets {
    double speed_mps;
    double bearing_rate_dps;  // clockwise positive
};

StepTargets targets_for(EnginePower power, const DynamicsParameters& dynamics, SpeedFactors factors) {
    // (1 + 1) / 2 is exactly 1: the thesis's robot's numbers, bit for bit.
    const double mean_factor = (factors.left + factors.right) / 2.0;
    switch (classify(power)) {
        // The bearing drifts with the speed (forward_drift_dps), so integrate() sets it.
        case Motion::forward: return {dynamics.top_speed_mps * mean_factor, 0.0};
        case Motion::brake: return {0.0, 0.0};
        // In place: any remaining forward speed brakes away while the robot turns.
        case Motion::rotate_left: return {0.0, -dynamics.rotation_dps * mean_factor};
        case Motion::rotate_right: return {0.0, dynamics.rotation_dps * mean_factor};
        case Motion::differential: break;
    }
    const double left_mps = power.left_percent / 100.0 * dynamics.top_speed_mps * factors.left;
    const double right_mps = power.right_percent / 100.0 * dynamics.top_speed_mps * factors.right;
    const double counter_clockwise_rps = (right_mps - left_mps) / dynamics.track_width_m;
    return {(left_mps + right_mps) / 2.0, -counter_clockwise_rps * degrees_per_radian};
}

// FORWARD with unequal sides: the common speed v drives the left side at left * v / mean and
// the right at right * v / mean, so the bearing turns clockwise at their difference over the
// track. Exactly 0 for equal sides, whatever the speed's sign.
double forward_drift_dps(double mean_speed_mps, const DynamicsParameters& dynamics, SpeedFactors factors) {
    if (factors.left == factors.right) {
        return 0.0;
    }
    const double mean_factor = (factors.left + factors.right) / 2.0;
    const double clockwise_rps = (factors.left - factors.right) / mean_factor * mean_speed_mps / dynamics.track_width_m;
    return clockwise_rps * degrees_per_radian;
}

}  // namespace

double approach_speed(double speed_mps, double target_mps, const DynamicsParameters& dynamics, double dt_s) {
    if (speed_mps == target_mps) {
        return speed_mps;
    }
    const bool speeding_up =
        (speed_mps >= 0.0 && target_mps > speed_mps) || (speed_mps <= 0.0 && target_mps < speed_mps);
    const double change = (speeding_up ? dynamics.acceleration_mps2 : dynamics.braking_mps2) * dt_s;
    if (target_mps > speed_mps) {
        const double next = std::min(speed_mps + change, target_mps);
        return (speed_mps < 0.0 && next > 0.0) ? 0.0 : next;
    }
    const double next = std::max(speed_mps - change, target_mps);
    return (speed_mps > 0.0 && next < 0.0) ? 0.0 : next;
}

Pose integrate(const Pose& pose, EnginePower power, const DynamicsParameters& dynamics, double dt_s,
               SpeedFactors factors) {
    StepTargets targets = targets_for(power, dynamics, factors);
    const double speed_before = pose.velocity_mps;
    const double speed_after = approach_speed(speed_before, targets.speed_mps, dynamics, dt_s);
    const double mean_speed = (speed_before + speed_after) / 2.0;
    if (classify(power) == Motion::forward) {
        targets.bearing_rate_dps = forward_drift_dps(mean_speed, dynamics, factors);
    }
    const double bearing_change_deg = targets.bearing_rate_dps * dt_s;

    Eigen::Vector2d position(pose.x_m, pose.y_m);
    position += heading(pose.bearing_deg + bearing_change_deg / 2.0) * (mean_speed * dt_s);

    Pose next;
    next.x_m = position.x();
    next.y_m = position.y();
    next.bearing_deg = diddy::wrap_bearing_deg(pose.bearing_deg + bearing_change_deg);
    next.velocity_mps = speed_after;
    next.angular_velocity_dps = targets.bearing_rate_dps;
    next.acceleration_mps2 = (speed_after - speed_before) / dt_s;
    return next;
}

}  // namespace diddy::simulator
