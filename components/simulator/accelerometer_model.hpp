#pragma once
// What an accelerometer on the robot measures, in the body frame (x forward, y left, z up):
// x the mean forward acceleration over the last step (so integrating it gives the speed back),
// y the centripetal acceleration v * omega (positive turning left), z +g (at rest it reads +g up).

#include "pose.hpp"

#include <Eigen/Core>

namespace diddy::simulator {

inline constexpr double standard_gravity_mps2 = 9.80665;

Eigen::Vector3d body_acceleration_mps2(const Pose& pose);

}  // namespace diddy::simulator
