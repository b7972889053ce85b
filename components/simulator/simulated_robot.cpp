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
      magnetometer_noise_(settings.magnetometer),
      accelerometer_noise_(settings.accelerometer),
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
    if (output.sample_due) {
        output.magnetic_field_ut =
            magnetometer_noise_.corrupt(body_field_ut(settings_.earth_field_ut, pose_.bearing_deg), random_);
        output.acceleration_mps2 = accelerometer_noise_.corrupt(body_acceleration_mps2(pose_), random_);
    }
    return output;
}

RobotState SimulatedRobot::state() const {
    std::ostringstream random;
    random << random_;
    return {pose_, power_, step_index_, random.str()};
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
}

}  // namespace diddy::simulator
