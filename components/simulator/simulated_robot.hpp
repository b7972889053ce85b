#pragma once
// The true robot: its pose, the power it drives with, and the sensors on it. It advances in
// fixed steps and says what each step publishes; it knows nothing of the bus or of time
// beyond its step count.

#include "engine_power.hpp"
#include "fault_schedule.hpp"
#include "pose.hpp"
#include "sensor_noise.hpp"
#include "simulator_settings.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace diddy::simulator {

// What one step publishes, all stamped with its utime.
struct StepOutput {
    int64_t utime = 0;
    int64_t step_index = 0;
    Pose pose;                                          // ground truth
    bool sample_due = false;                            // a sensor sample was due at this step
    // Body frame, one per magnetometer in the order of SimulatorSettings::magnetometers; each
    // absent when not due, dropped or silenced by a fault.
    std::vector<std::optional<Eigen::Vector3d>> magnetic_fields_ut;
    std::optional<Eigen::Vector3d> acceleration_mps2;   // body frame; absent when not due, dropped or silenced
    int silenced_samples = 0;                           // due, but kept back by a silent fault
    bool battery_due = false;
    std::optional<double> battery_volts;                // absent when not due or silenced
    std::vector<Fault> faults_taking_effect;            // the faults in effect from this step on

    int published_samples() const {
        int published = acceleration_mps2.has_value() ? 1 : 0;
        for (const auto& field : magnetic_fields_ut) published += field.has_value() ? 1 : 0;
        return published;
    }
    bool has_samples() const { return published_samples() > 0; }
    // Every sample due was published, but those a fault keeps silent: no answer to them can come.
    bool has_all_samples() const {
        return sample_due && published_samples() + silenced_samples == static_cast<int>(magnetic_fields_ut.size()) + 1;
    }
};

// What a reload hands across.
struct RobotState {
    Pose pose;
    EnginePower power;
    int64_t step_index = 0;
    std::string random_state;  // the generator, as std::mt19937_64 writes itself
    // Each sensor's last published reading, which it repeats while stuck.
    std::map<std::string, Eigen::Vector3d> last_readings;
    std::optional<double> last_battery_volts;
};

class SimulatedRobot {
public:
    explicit SimulatedRobot(const SimulatorSettings& settings);

    void set_power(EnginePower power) { power_ = power; }
    EnginePower power() const { return power_; }

    // One step of step_ms with the current power.
    void advance();
    // The samples of the current step, as the faults in effect leave them. Draws noise and
    // dropout: call it once per step.
    StepOutput observe(int64_t utime);

    const Pose& pose() const { return pose_; }
    int64_t step_index() const { return step_index_; }

    RobotState state() const;
    void restore(const RobotState& state);  // throws std::invalid_argument on a bad random_state

private:
    // One sensor's sample, or nothing; `silenced` when a fault keeps it quiet.
    std::optional<Eigen::Vector3d> sample(const std::string& sensor, const NoiseParameters& configured,
                                          const Eigen::Vector3d& truth, double elapsed_s, bool& silenced);
    std::optional<double> battery(double elapsed_s);

    SimulatorSettings settings_;
    FaultSchedule faults_;
    std::mt19937_64 random_;
    Pose pose_;
    EnginePower power_;
    int64_t step_index_ = 0;
    std::size_t faults_in_effect_ = 0;  // of faults_, the first ones: taken effect and logged
    std::map<std::string, Eigen::Vector3d> last_readings_;
    std::optional<double> last_battery_volts_;
};

}  // namespace diddy::simulator
