#pragma once
// How the true robot moves: one fixed step of the thesis's dynamics (7.3.3, RobotConstants
// of Figure 8.18), or a plain differential drive for powers outside the thesis's four patterns.
// Pure arithmetic on its inputs, so the same inputs give bit-identical poses.

#include "engine_power.hpp"
#include "pose.hpp"

namespace diddy::simulator {

struct DynamicsParameters {
    double acceleration_mps2 = 0.01;  // speeding up
    double braking_mps2 = 0.04;       // slowing down (a magnitude)
    double top_speed_mps = 0.08;      // at 100 % on both sides
    double rotation_dps = 23.0;       // turning in place, ROTATE_LEFT / ROTATE_RIGHT
    double track_width_m = 0.2;       // between the wheels, differential drive only
};

// How fast each side really drives for the power it is given, as a factor of the nominal
// (SimulatedRobot draws them once per run, run_draws.hpp). Two sides never match exactly: what
// remains after calibration, the battery and the floor. (1, 1) is the thesis's robot, bit for bit.
struct SpeedFactors {
    double left = 1.0;
    double right = 1.0;
};

// The speed after dt_s when heading for target_mps: growing in magnitude at the acceleration,
// shrinking at the braking rate, never overshooting the target and stopping at zero for the
// step in which it would cross it (braking never reverses the robot).
double approach_speed(double speed_mps, double target_mps, const DynamicsParameters& dynamics, double dt_s);

// The pose after one step of dt_s with power. Position moves with the step's mean speed
// along the bearing at mid-step. With speed factors other than (1, 1):
//   FORWARD     drives at top_speed_mps * (left + right) / 2 and drifts: each side moves at its
//               factor times the common speed v, so the bearing turns at
//               (left - right) / ((left + right) / 2) * v / track_width_m rad/s (clockwise,
//               left faster turns right), (left - right) * top_speed_mps / track_width_m at the
//               top speed; the drift follows the speed, so the robot does not turn as it starts.
//   ROTATE_*    turns at rotation_dps * (left + right) / 2.
//   otherwise   each side's speed is scaled by its factor.
Pose integrate(const Pose& pose, EnginePower power, const DynamicsParameters& dynamics, double dt_s,
               SpeedFactors factors = {});

}  // namespace diddy::simulator
