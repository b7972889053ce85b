#pragma once
// How real the simulated sensors and motors are: the `sensors` key of [simulator] names a
// profile, which sets the defaults of the keys below; any key given in the table overrides it.
//
//   "clean"    none of it (every value 0, none, or factor 1): the simulator as it was before
//              the profiles, bit for bit
//   "xloborg"  the XLoBorg's chips from their datasheets (NXP MMA8452Q accelerometer, NXP
//              MAG3110 magnetometer), a hand-assembled chassis, and two motors that differ
//              by a few percent; docs/simulator-sensors.md has every value and its source
//
// A profile also sets mag_noise_ut (SimulatorSettings::magnetometer.stddev): the MAG3110's rms
// noise. What is drawn once per run from these parameters is in run_draws.hpp.

#include "kinematics.hpp"
#include "mounting_tilt.hpp"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace diddy::simulator {

struct SimulatorSettings;

// The accelerometer's zero-g offset drifts with the temperature from its value at this one.
inline constexpr double accel_offset_reference_c = 25.0;

struct SensorProfile {
    std::string name = "clean";

    // The accelerometer (accelerometer_chip.hpp).
    int accel_range_g = 0;                    // 2, 4 or 8: 12-bit output, clamped at the range; 0: none
    double accel_noise_density_ug = 0.0;      // µg/√Hz, on top of accel_noise_mps2
    std::optional<double> accel_rate_hz;      // the chip's output data rate; none: sensor_rate_hz
    Eigen::Vector3d accel_zero_g_offset_sd_mg = Eigen::Vector3d::Zero();  // per axis, drawn per run
    double accel_offset_tempco_mg_per_c = 0.0;  // offset drift per °C from 25 °C, its sign drawn per axis

    // The mounting (mounting_tilt.hpp), seen by both sensors.
    double tilt_sd_deg = 0.0;                 // roll and pitch each drawn N(0, sd) per run
    std::optional<Tilt> tilt;                 // tilt_deg = [roll, pitch]: instead of the draw

    // The magnetometer (magnetometer_chip.hpp); its noise is mag_noise_ut.
    double mag_resolution_ut = 0.0;           // µT per count; 0: none
    double mag_range_ut = 0.0;                // the full scale, each axis clamped at ±; 0: none
    double mag_hard_iron_sd_ut = 0.0;         // per axis, drawn per run for each magnetometer
    std::optional<Eigen::Vector3d> mag_hard_iron_ut;  // instead of the draw, for every magnetometer
    double motor_field_ut = 0.0;              // per side at full power, a direction drawn per run (motor_field.hpp)

    // The motors (kinematics.hpp).
    double motor_speed_sd = 0.0;              // each side's speed factor drawn N(1, sd) per run
    std::optional<SpeedFactors> motor_speed_factors;  // [left, right]: instead of the draw

    double accel_output_rate_hz(double sensor_rate_hz) const { return accel_rate_hz.value_or(sensor_rate_hz); }
};

// The names apply_sensor_profile knows, "clean" first.
const std::vector<std::string>& sensor_profile_names();

// The profile `name` with its values.
SensorProfile sensor_profile(std::string_view name);

// Sets every value the profile governs in `settings` (settings.sensors and
// settings.magnetometer.stddev) to profile `name`'s. Throws std::invalid_argument naming the
// known profiles when there is no such profile.
void apply_sensor_profile(SimulatorSettings& settings, std::string_view name);

}  // namespace diddy::simulator
