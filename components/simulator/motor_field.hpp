#pragma once
// The motors' own field at the compass. Each side's current makes a field in a fixed direction
// of the body frame (the wires and the motors do not move), in proportion to that side's power
// and with its sign: reversing a side reverses its field. So driving forward (+, +) and turning
// in place (-, +) bend the compass differently, and an estimator cannot learn one offset for both.
// No datasheet gives it: its size is an assumption (docs/simulator-sensors.md).

#include "engine_power.hpp"

#include <Eigen/Core>

namespace diddy::simulator {

struct MotorField {
    Eigen::Vector3d left_ut = Eigen::Vector3d::Zero();   // at +100 % on the left side, body frame
    Eigen::Vector3d right_ut = Eigen::Vector3d::Zero();  // at +100 % on the right side

    bool none() const { return left_ut.isZero(0.0) && right_ut.isZero(0.0); }
};

// left_ut * left_percent / 100 + right_ut * right_percent / 100.
Eigen::Vector3d motor_field_ut(const MotorField& field, EnginePower power);

}  // namespace diddy::simulator
