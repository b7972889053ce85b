#include "accelerometer_model.hpp"

#include <numbers>

namespace diddy::simulator {

Eigen::Vector3d body_acceleration_mps2(const Pose& pose) {
    // The bearing grows clockwise; omega for the body's y (left) axis is counter-clockwise.
    const double counter_clockwise_rps = -pose.angular_velocity_dps * std::numbers::pi / 180.0;
    return {pose.acceleration_mps2, pose.velocity_mps * counter_clockwise_rps, standard_gravity_mps2};
}

}  // namespace diddy::simulator
