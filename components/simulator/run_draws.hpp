#pragma once
// What one run of the simulated robot is, as a real robot is on the day: drawn once, when the
// SimulatedRobot is made, from its own generator (random_streams.hpp), so the same seed gives
// the same robot and the profile's draws never shift the noise of the samples. Every quantity
// is drawn in a fixed order whether its effect is on or not, so turning one effect on leaves
// the others' draws as they were. With the clean profile everything is 0 and the factors 1.

#include "kinematics.hpp"
#include "motor_field.hpp"
#include "mounting_tilt.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace diddy::simulator {

struct SimulatorSettings;

struct RunDraws {
    Eigen::Vector3d accel_zero_g_offset_mg = Eigen::Vector3d::Zero();  // N(0, sd) per axis
    // The offset's drift at temperature_c: tempco * (temperature_c - 25 °C), a sign drawn per axis.
    Eigen::Vector3d accel_temperature_offset_mg = Eigen::Vector3d::Zero();
    Tilt tilt;                                     // tilt_deg, or N(0, tilt_sd_deg) each
    std::vector<Eigen::Vector3d> mag_hard_iron_ut;  // one per magnetometer, in the settings' order
    MotorField motor_field;                        // motor_field_ut each side, in a random direction
    SpeedFactors speed_factors;                    // motor_speed_factors, or N(1, motor_speed_sd) each

    // What the accelerometer reads at rest beyond the truth, in mg: what an estimator learns.
    Eigen::Vector3d accel_offset_mg() const { return accel_zero_g_offset_mg + accel_temperature_offset_mg; }
};

RunDraws draw_run(const SimulatorSettings& settings);

// One line for the log: "this run: accelerometer zero-g offset (…) mg, tilt roll … pitch … deg,
// hard iron sim_mag (…) µT, motor field …, motor speed factors left … right …".
std::string describe(const RunDraws& draws, const std::vector<std::string>& magnetometers);

}  // namespace diddy::simulator
