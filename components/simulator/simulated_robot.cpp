#include "simulated_robot.hpp"

#include <diddy/bearing.hpp>

#include "accelerometer_chip.hpp"
#include "accelerometer_model.hpp"
#include "kinematics.hpp"
#include "magnetometer_chip.hpp"
#include "magnetometer_model.hpp"
#include "random_streams.hpp"

#include <sstream>
#include <stdexcept>

namespace diddy::simulator {

SimulatedRobot::SimulatedRobot(const SimulatorSettings& settings)
    : settings_(settings),
      faults_(settings.faults),
      random_(settings.seed),
      chip_random_(chip_noise_seed(settings.seed)),
      draws_(draw_run(settings)),
      level_to_body_(level_to_body(draws_.tilt)),
      accel_chip_noise_sd_mps2_(accel_noise_sd_mps2(settings.sensors.accel_noise_density_ug,
                                                    settings.sensors.accel_output_rate_hz(settings.sensor_rate_hz))),
      pose_(settings.start),
      battery_(settings.battery) {
    pose_.bearing_deg = diddy::wrap_bearing_deg(pose_.bearing_deg);
}

Pose SimulatedRobot::proposed() const {
    return integrate(pose_, power_, settings_.dynamics, settings_.step_s(), draws_.speed_factors);
}

void SimulatedRobot::advance(const std::string* robot_in_way) {
    const Pose next = proposed();
    ++step_index_;
    if (!settings_.battery.none()) {
        // Also a step a wall refuses: the motors stall, and draw from the battery all the same.
        battery_.step(power_, pose_.x_m, pose_.y_m, closed_battery_volts(settings_.elapsed_s(step_index_)),
                      settings_.step_s());
    }
    std::optional<map::Blockage> blocked;
    if (settings_.world) {
        blocked = map::where_blocked(*settings_.world, settings_.footprint, {next.x_m, next.y_m, next.bearing_deg});
    }
    if (blocked || robot_in_way) {
        if (!in_contact()) ++contacts_;  // a contact's onset, with a wall or a robot alike
        contact_ = blocked;
        robot_contact_ = robot_in_way ? std::optional<std::string>(*robot_in_way) : std::nullopt;
        // The wall (or the robot) takes the step: no motion, and what the sensors feel of it is a stop.
        pose_.acceleration_mps2 = -pose_.velocity_mps / settings_.step_s();
        pose_.velocity_mps = 0.0;
        pose_.angular_velocity_dps = 0.0;
        return;
    }
    contact_.reset();
    robot_contact_.reset();
    pose_ = next;
}

Eigen::Vector3d SimulatedRobot::field_at_magnetometers_ut() const {
    Eigen::Vector3d field = body_field_ut(settings_.earth_field_ut, pose_.bearing_deg);
    if (!draws_.tilt.level()) field = level_to_body_ * field;
    if (!draws_.motor_field.none()) field += motor_field_ut(draws_.motor_field, power_);
    return field;
}

Eigen::Vector3d SimulatedRobot::accelerometer_input_mps2() {
    Eigen::Vector3d acceleration = body_acceleration_mps2(pose_);
    if (!draws_.tilt.level()) acceleration = level_to_body_ * acceleration;
    const Eigen::Vector3d offset_mg = draws_.accel_offset_mg();
    if (!offset_mg.isZero(0.0)) acceleration += milli_g_to_mps2(offset_mg);
    if (accel_chip_noise_sd_mps2_ > 0.0) {
        // Drawn for every sample due, whatever the faults, from a generator of its own: the
        // configured noise's sequence stays as it was.
        for (int axis = 0; axis < 3; ++axis) {
            acceleration[axis] += std::normal_distribution<double>(0.0, accel_chip_noise_sd_mps2_)(chip_random_);
        }
    }
    return acceleration;
}

Eigen::Vector3d SimulatedRobot::chip_output(Chip chip, const Eigen::Vector3d& reading) const {
    const SensorProfile& sensors = settings_.sensors;
    if (chip == Chip::accelerometer) {
        return sensors.accel_range_g == 0 ? reading : quantise_acceleration_mps2(reading, sensors.accel_range_g);
    }
    if (sensors.mag_resolution_ut == 0.0 && sensors.mag_range_ut == 0.0) return reading;
    return quantise_field_ut(reading, sensors.mag_resolution_ut, sensors.mag_range_ut);
}

StepOutput SimulatedRobot::observe(int64_t utime) {
    StepOutput output;
    output.utime = utime;
    output.step_index = step_index_;
    output.pose = pose_;
    output.sample_due = step_index_ % settings_.steps_per_sample() == 0;
    output.battery_due = step_index_ % settings_.steps_per_battery() == 0;
    const double elapsed = settings_.elapsed_s(step_index_);
    const std::size_t in_effect = faults_.count_by(elapsed);
    for (; faults_in_effect_ < in_effect; ++faults_in_effect_) {
        output.faults_taking_effect.push_back(faults_.faults()[faults_in_effect_]);
    }
    output.magnetic_fields_ut.resize(settings_.magnetometers.size());
    if (output.sample_due) {
        const Eigen::Vector3d field = field_at_magnetometers_ut();
        for (std::size_t i = 0; i < settings_.magnetometers.size(); ++i) {
            Eigen::Vector3d truth = field;
            if (!draws_.mag_hard_iron_ut[i].isZero(0.0)) truth += draws_.mag_hard_iron_ut[i];
            bool silenced = false;
            output.magnetic_fields_ut[i] =
                sample(settings_.magnetometers[i], Chip::magnetometer, settings_.magnetometer, truth, elapsed, silenced);
            output.silenced_samples += silenced ? 1 : 0;
        }
        bool silenced = false;
        output.acceleration_mps2 = sample(accelerometer_name, Chip::accelerometer, settings_.accelerometer,
                                          accelerometer_input_mps2(), elapsed, silenced);
        output.silenced_samples += silenced ? 1 : 0;
    }
    if (output.battery_due) {
        output.battery_volts = battery(elapsed);
    }
    return output;
}

std::optional<Eigen::Vector3d> SimulatedRobot::sample(const std::string& sensor, Chip chip,
                                                      const NoiseParameters& configured, const Eigen::Vector3d& truth,
                                                      double elapsed_s, bool& silenced) {
    const SensorCondition condition = faults_.condition(sensor, elapsed_s);
    NoiseParameters noise = configured;
    if (condition.noise_stddev) noise.stddev = *condition.noise_stddev;
    if (condition.bias) noise.bias += *condition.bias;
    // Drawn whatever the faults, so a silent or stuck sensor leaves the others' noise as it was.
    std::optional<Eigen::Vector3d> reading = SensorNoise(noise).corrupt(truth, random_);
    silenced = condition.silent;
    if (silenced || !reading) {
        return std::nullopt;
    }
    const auto last = last_readings_.find(sensor);
    if (condition.stuck && last != last_readings_.end()) {
        return last->second;
    }
    // The chip's output last: what it publishes lies on its count grid, bias and noise included.
    const Eigen::Vector3d published = chip_output(chip, *reading);
    last_readings_[sensor] = published;  // stuck with none yet: this first one is what it repeats
    return published;
}

std::optional<double> SimulatedRobot::battery(double elapsed_s) {
    const SensorCondition condition = faults_.condition(battery_name, elapsed_s);
    if (condition.silent) {
        return std::nullopt;
    }
    if (!condition.stuck || !last_battery_volts_) {
        last_battery_volts_ = battery_.volts(closed_battery_volts(elapsed_s));
    }
    return last_battery_volts_;
}

double SimulatedRobot::closed_battery_volts(double elapsed_s) const {
    return faults_.battery_volts(elapsed_s, settings_.battery_volts, settings_.battery_drain_v_per_s);
}

RobotState SimulatedRobot::state() const {
    std::ostringstream random;
    random << random_;
    std::ostringstream chip_random;
    chip_random << chip_random_;
    return {pose_, power_, step_index_, random.str(), chip_random.str(), last_readings_, last_battery_volts_, contacts_,
            battery_.offset_volts()};
}

namespace {

// A generator as it was saved, or freshly seeded when none was.
std::mt19937_64 generator(const std::string& saved, uint64_t seed, const char* which) {
    std::mt19937_64 random(seed);
    if (!saved.empty()) {
        std::istringstream text(saved);
        text >> random;
        if (!text) {
            throw std::invalid_argument(std::string("the saved ") + which + " state does not parse");
        }
    }
    return random;
}

}  // namespace

void SimulatedRobot::restore(const RobotState& state) {
    std::mt19937_64 random = generator(state.random_state, settings_.seed, "random generator");
    std::mt19937_64 chip_random = generator(state.chip_random_state, chip_noise_seed(settings_.seed), "chip noise generator");
    random_ = random;
    chip_random_ = chip_random;
    pose_ = state.pose;
    power_ = state.power;
    step_index_ = state.step_index;
    last_readings_ = state.last_readings;
    last_battery_volts_ = state.last_battery_volts;
    contacts_ = state.contacts;
    battery_.restore(state.battery_offset_volts);
    // The restored step was published before: its faults have taken effect and been logged.
    faults_in_effect_ = faults_.count_by(settings_.elapsed_s(step_index_));
}

}  // namespace diddy::simulator
