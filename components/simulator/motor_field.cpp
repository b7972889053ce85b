#include "motor_field.hpp"

namespace diddy::simulator {

Eigen::Vector3d motor_field_ut(const MotorField& field, EnginePower power) {
    return field.left_ut * (power.left_percent / 100.0) + field.right_ut * (power.right_percent / 100.0);
}

}  // namespace diddy::simulator
