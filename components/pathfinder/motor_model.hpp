#pragma once
// What the robot does with the engine power it is commanded (DIDDY_ENGINE_POWER): the fused
// estimator's process model. The power splits into a common part (both sides the same way:
// driving) and a differential part (opposite ways: turning in place); the calibration's curves
// (diddy-ctl calibrate speed, calibrate rotation) give the speed and the turn rate of each.
// The speed follows its target as the thesis's robot does (7.3.3): up at acceleration_mps2,
// down at braking_mps2, and within time_constant_s of the target as a first-order lag, so that
// the model is smooth where a Kalman filter linearises it.

#include "motion_calibration.hpp"

#include <utility>

namespace diddy::pathfinder {

// Percent of full power per side, as the robot published it.
struct CommandedPower {
    double left_percent = 0.0;
    double right_percent = 0.0;

    double common_percent() const { return (left_percent + right_percent) / 2.0; }
    double differential_percent() const { return (left_percent - right_percent) / 2.0; }
    bool operator==(const CommandedPower&) const = default;
};

struct MotorModelSettings {
    // The thesis's RobotConstants (Figure 8.18) until the robot is calibrated.
    calibration::PowerCurve speed_mps{{100.0}, {0.08}};
    calibration::PowerCurve rotation_dps{{100.0}, {23.0}};
    double acceleration_mps2 = 0.01;
    double braking_mps2 = 0.04;
    double time_constant_s = 0.1;
};

struct MotorTargets {
    double speed_mps = 0.0;       // forward, what the common part drives at
    double turn_rate_dps = 0.0;   // compass, clockwise positive (left side faster)
};

// The model's forward acceleration at speed v heading for target, and its derivative by v.
struct ModelAcceleration {
    double mps2 = 0.0;
    double per_speed = 0.0;    // d(mps2)/d(v): -1/time_constant near the target, else 0
    bool near_target = false;  // within the lag: the acceleration depends on the target too
};

class MotorModel {
public:
    explicit MotorModel(MotorModelSettings settings) : settings_(std::move(settings)) {}

    MotorTargets targets(const CommandedPower& power) const;
    ModelAcceleration acceleration(double speed_mps, double target_mps) const;
    const MotorModelSettings& settings() const { return settings_; }

private:
    MotorModelSettings settings_;
};

}  // namespace diddy::pathfinder
