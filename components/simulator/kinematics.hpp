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

// The speed after dt_s when heading for target_mps: growing in magnitude at the acceleration,
// shrinking at the braking rate, never overshooting the target and stopping at zero for the
// step in which it would cross it (braking never reverses the robot).
double approach_speed(double speed_mps, double target_mps, const DynamicsParameters& dynamics, double dt_s);

// The pose after one step of dt_s with power. Position moves with the step's mean speed
// along the bearing at mid-step.
Pose integrate(const Pose& pose, EnginePower power, const DynamicsParameters& dynamics, double dt_s);

}  // namespace diddy::simulator
