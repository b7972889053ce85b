#include "sensor_profile.hpp"

#include "simulator_settings.hpp"

#include <stdexcept>

namespace diddy::simulator {
namespace {

// The XLoBorg's figures; docs/simulator-sensors.md gives each one's source and what is assumed.
constexpr int mma8452q_range_g = 2;                  // the robot profiles' accel_range_g (1 mg per count)
constexpr double mma8452q_noise_density_ug = 99.0;   // datasheet: 99 µg/√Hz
constexpr double mma8452q_zero_g_offset_mg = 17.0;   // datasheet: typical ±17 mg, taken as one standard deviation
constexpr double mma8452q_offset_tempco_mg_per_c = 0.15;  // datasheet: typical ±0.15 mg/°C
constexpr double chassis_tilt_sd_deg = 1.0;          // assumption: a hand-assembled chassis
constexpr double mag3110_resolution_ut = 0.1;        // datasheet: 0.10 µT per count
constexpr double mag3110_full_scale_ut = 1000.0;     // datasheet: ±1000 µT
constexpr double mag3110_noise_ut = 0.25;            // datasheet: "noise down to 0.25 µT rms"
// NXP support: the zero-flux offset varies up to ±100 µT from unit to unit; taken as two
// standard deviations. The robot's own iron adds to it on the real robot.
constexpr double mag3110_hard_iron_sd_ut = 50.0;
constexpr double motor_field_at_full_power_ut = 0.5;  // assumption: to be measured on the robot
constexpr double motor_speed_sd = 0.02;               // assumption: a few percent left after calibration

SensorProfile xloborg() {
    SensorProfile profile;
    profile.name = "xloborg";
    profile.accel_range_g = mma8452q_range_g;
    profile.accel_noise_density_ug = mma8452q_noise_density_ug;
    profile.accel_zero_g_offset_sd_mg = Eigen::Vector3d::Constant(mma8452q_zero_g_offset_mg);
    profile.accel_offset_tempco_mg_per_c = mma8452q_offset_tempco_mg_per_c;
    profile.tilt_sd_deg = chassis_tilt_sd_deg;
    profile.mag_resolution_ut = mag3110_resolution_ut;
    profile.mag_range_ut = mag3110_full_scale_ut;
    profile.mag_hard_iron_sd_ut = mag3110_hard_iron_sd_ut;
    profile.motor_field_ut = motor_field_at_full_power_ut;
    profile.motor_speed_sd = motor_speed_sd;
    return profile;
}

double magnetometer_noise_ut(std::string_view name) { return name == "xloborg" ? mag3110_noise_ut : 0.0; }

}  // namespace

const std::vector<std::string>& sensor_profile_names() {
    static const std::vector<std::string> names{"clean", "xloborg"};
    return names;
}

SensorProfile sensor_profile(std::string_view name) {
    if (name == "clean") return SensorProfile{};
    if (name == "xloborg") return xloborg();
    std::string known;
    for (const auto& each : sensor_profile_names()) known += (known.empty() ? "\"" : ", \"") + each + "\"";
    throw std::invalid_argument("no sensor profile \"" + std::string(name) + "\": the profiles are " + known);
}

void apply_sensor_profile(SimulatorSettings& settings, std::string_view name) {
    settings.sensors = sensor_profile(name);
    settings.magnetometer.stddev = magnetometer_noise_ut(name);
}

}  // namespace diddy::simulator
