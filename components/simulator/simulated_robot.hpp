#pragma once
// The true robot: its pose, the power it drives with, and the sensors on it. It advances in
// fixed steps and says what each step publishes; it knows nothing of the bus or of time
// beyond its step count.
//
// A sample, from the truth to what is published (each step only when its effect is on, so a
// clean profile publishes what it did before the profiles, bit for bit):
//   magnetometer   the Earth's field in the level frame -> the mounting's tilt -> + the motors'
//                  field -> + the chip's hard iron -> the configured bias, noise and dropout and
//                  the faults (sensor_noise.hpp) -> the chip's resolution and full scale
//   accelerometer  the body acceleration and gravity in the level frame -> the tilt -> + the
//                  zero-g offset and its temperature drift -> + the chip's noise density ->
//                  the configured bias, noise, dropout and faults -> the chip's 12-bit output
// The run's offsets, tilt, hard iron, motor fields and speed factors are drawn once, at
// construction (draws()); a side's speed factor scales its speed in advance().

#include "battery_model.hpp"
#include "engine_power.hpp"
#include "fault_schedule.hpp"
#include "pose.hpp"
#include "run_draws.hpp"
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
    std::size_t robot = 0;  // which of the simulator's robots (Stepper::robot_name)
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
    std::string chip_random_state;  // the chip noise's generator; "" when saved before it existed
    // Each sensor's last published reading, which it repeats while stuck.
    std::map<std::string, Eigen::Vector3d> last_readings;
    std::optional<double> last_battery_volts;
    int64_t contacts = 0;  // so that a reload goes on counting (DIDDY_GROUND_TRUTH's contacts)
    // What the motors drained and the chargers charged so far (battery_model.hpp); 0 when saved
    // before the battery model existed.
    double battery_offset_volts = 0.0;
};

class SimulatedRobot {
public:
    explicit SimulatedRobot(const SimulatorSettings& settings);

    void set_power(EnginePower power) { power_ = power; }
    EnginePower power() const { return power_; }

    // Where one step of step_ms with the current power would take it, walls or not.
    Pose proposed() const;
    // One step of step_ms with the current power, which also drains the battery (and a charger
    // where the step begins charges it: battery_model.hpp). On a map (SimulatorSettings::world),
    // a step that would put the footprint on a wall is not taken: the robot stands where it was,
    // its speed 0, in contact with that wall until a step takes it away. So with `robot_in_way`,
    // the name of another robot this step would run into (Stepper decides, for both at once).
    void advance(const std::string* robot_in_way = nullptr);
    // The world the robot meets from the next step on (obstacles placed or taken away).
    void set_world(std::shared_ptr<const map::OccupancyGrid> world) { settings_.world = std::move(world); }
    // Contacts with a wall since the start: each time a step found the way blocked after one
    // that was not. The wall's cell of the last one, while in contact.
    int64_t contacts() const { return contacts_; }
    const std::optional<map::Blockage>& contact() const { return contact_; }
    // The other robot it is in contact with ("" for the robot with no name), while it is.
    const std::optional<std::string>& robot_contact() const { return robot_contact_; }
    bool in_contact() const { return contact_.has_value() || robot_contact_.has_value(); }
    // The samples of the current step, as the faults in effect leave them. Draws noise and
    // dropout: call it once per step.
    StepOutput observe(int64_t utime);

    const Pose& pose() const { return pose_; }
    int64_t step_index() const { return step_index_; }
    // What this run is: drawn from the settings' seed at construction, the same after a restore.
    const RunDraws& draws() const { return draws_; }

    RobotState state() const;
    void restore(const RobotState& state);  // throws std::invalid_argument on a generator state that does not parse

private:
    enum class Chip { magnetometer, accelerometer };

    // What reaches each chip before its own noise, in the body frame.
    Eigen::Vector3d field_at_magnetometers_ut() const;
    Eigen::Vector3d accelerometer_input_mps2();  // draws the chip's noise
    // One sensor's sample, or nothing; `silenced` when a fault keeps it quiet.
    std::optional<Eigen::Vector3d> sample(const std::string& sensor, Chip chip, const NoiseParameters& configured,
                                          const Eigen::Vector3d& truth, double elapsed_s, bool& silenced);
    Eigen::Vector3d chip_output(Chip chip, const Eigen::Vector3d& reading) const;
    std::optional<double> battery(double elapsed_s);
    double closed_battery_volts(double elapsed_s) const;  // the fault schedule's, of time alone

    SimulatorSettings settings_;
    FaultSchedule faults_;
    std::mt19937_64 random_;       // the configured noise and dropout (random_streams.hpp)
    std::mt19937_64 chip_random_;  // the accelerometer chip's noise density
    RunDraws draws_;
    Eigen::Matrix3d level_to_body_;  // the board's tilt, draws_.tilt
    double accel_chip_noise_sd_mps2_ = 0.0;
    Pose pose_;
    EnginePower power_;
    int64_t step_index_ = 0;
    std::size_t faults_in_effect_ = 0;  // of faults_, the first ones: taken effect and logged
    std::map<std::string, Eigen::Vector3d> last_readings_;
    std::optional<double> last_battery_volts_;
    BatteryModel battery_;
    int64_t contacts_ = 0;
    std::optional<map::Blockage> contact_;
    std::optional<std::string> robot_contact_;
};

}  // namespace diddy::simulator
