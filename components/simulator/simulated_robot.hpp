#pragma once
// The true robot: its pose, the power it drives with, and the sensors on it. It advances in
// fixed steps and says what each step publishes; it knows nothing of the bus or of time
// beyond its step count.

#include "engine_power.hpp"
#include "pose.hpp"
#include "sensor_noise.hpp"
#include "simulator_settings.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <random>
#include <string>

namespace diddy::simulator {

// What one step publishes, all stamped with its utime.
struct StepOutput {
    int64_t utime = 0;
    int64_t step_index = 0;
    Pose pose;                                          // ground truth
    bool sample_due = false;                            // a sensor sample was due at this step
    std::optional<Eigen::Vector3d> magnetic_field_ut;   // body frame; absent when not due or dropped
    std::optional<Eigen::Vector3d> acceleration_mps2;   // body frame; absent when not due or dropped
    bool battery_due = false;

    bool has_samples() const { return magnetic_field_ut.has_value() || acceleration_mps2.has_value(); }
    bool has_all_samples() const { return magnetic_field_ut.has_value() && acceleration_mps2.has_value(); }
};

// What a reload hands across.
struct RobotState {
    Pose pose;
    EnginePower power;
    int64_t step_index = 0;
    std::string random_state;  // the generator, as std::mt19937_64 writes itself
};

class SimulatedRobot {
public:
    explicit SimulatedRobot(const SimulatorSettings& settings);

    void set_power(EnginePower power) { power_ = power; }
    EnginePower power() const { return power_; }

    // One step of step_ms with the current power.
    void advance();
    // The samples of the current step. Draws noise and dropout: call it once per step.
    StepOutput observe(int64_t utime);

    const Pose& pose() const { return pose_; }
    int64_t step_index() const { return step_index_; }

    RobotState state() const;
    void restore(const RobotState& state);  // throws std::invalid_argument on a bad random_state

private:
    SimulatorSettings settings_;
    SensorNoise magnetometer_noise_;
    SensorNoise accelerometer_noise_;
    std::mt19937_64 random_;
    Pose pose_;
    EnginePower power_;
    int64_t step_index_ = 0;
};

}  // namespace diddy::simulator
