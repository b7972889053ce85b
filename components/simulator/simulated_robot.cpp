#include "simulated_robot.hpp"

#include <diddy/bearing.hpp>

#include "accelerometer_model.hpp"
#include "kinematics.hpp"
#include "magnetometer_model.hpp"

#include <sstream>
#include <stdexcept>

namespace diddy::simulator {

SimulatedRobot::SimulatedRobot(const SimulatorSettings& settings)
    : settings_(settings),
      faults_(settings.faults),
      random_(settings.seed),
      pose_(settings.start) {
    pose_.bearing_deg = diddy::wrap_bearing_deg(pose_.bearing_deg);
}

void SimulatedRobot::advance() {
    pose_ = integrate(pose_, power_, settings_.dynamics, settings_.step_s());
    ++step_index_;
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
        const Eigen::Vector3d field = body_field_ut(settings_.earth_field_ut, pose_.bearing_deg);
        for (std::size_t i = 0; i < settings_.magnetometers.size(); ++i) {
            bool silenced = false;
            output.magnetic_fields_ut[i] =
                sample(settings_.magnetometers[i], settings_.magnetometer, field, elapsed, silenced);
            output.silenced_samples += silenced ? 1 : 0;
        }
        bool silenced = false;
        output.acceleration_mps2 =
            sample(accelerometer_name, settings_.accelerometer, body_acceleration_mps2(pose_), elapsed, silenced);
        output.silenced_samples += silenced ? 1 : 0;
    }
    if (output.battery_due) {
        output.battery_volts = battery(elapsed);
    }
    return output;
}

std::optional<Eigen::Vector3d> SimulatedRobot::sample(const std::string& sensor, const NoiseParameters& configured,
                                                      const Eigen::Vector3d& truth, double elapsed_s, bool& silenced) {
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
    last_readings_[sensor] = *reading;  // stuck with none yet: this first one is what it repeats
    return reading;
}

std::optional<double> SimulatedRobot::battery(double elapsed_s) {
    const SensorCondition condition = faults_.condition(battery_name, elapsed_s);
    if (condition.silent) {
        return std::nullopt;
    }
    if (!condition.stuck || !last_battery_volts_) {
        last_battery_volts_ = faults_.battery_volts(elapsed_s, settings_.battery_volts, settings_.battery_drain_v_per_s);
    }
    return last_battery_volts_;
}

RobotState SimulatedRobot::state() const {
    std::ostringstream random;
    random << random_;
    return {pose_, power_, step_index_, random.str(), last_readings_, last_battery_volts_};
}

void SimulatedRobot::restore(const RobotState& state) {
    std::mt19937_64 random;
    if (!state.random_state.empty()) {
        std::istringstream text(state.random_state);
        text >> random;
        if (!text) {
            throw std::invalid_argument("the saved random generator state does not parse");
        }
    } else {
        random.seed(settings_.seed);
    }
    random_ = random;
    pose_ = state.pose;
    power_ = state.power;
    step_index_ = state.step_index;
    last_readings_ = state.last_readings;
    last_battery_volts_ = state.last_battery_volts;
    // The restored step was published before: its faults have taken effect and been logged.
    faults_in_effect_ = faults_.count_by(settings_.elapsed_s(step_index_));
}

}  // namespace diddy::simulator
