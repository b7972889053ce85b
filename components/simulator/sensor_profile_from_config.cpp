#include "sensor_profile_from_config.hpp"

#include "accelerometer_chip.hpp"

#include <string>

namespace diddy::simulator {
namespace {

Eigen::Vector3d vector(const diddy::Config& config, const std::string& key, const Eigen::Vector3d& fallback,
                       diddy::Range range = {}) {
    const auto values = config.get_array<3>(key, {fallback.x(), fallback.y(), fallback.z()}, range);
    return {values[0], values[1], values[2]};
}

int accel_range_g(const diddy::Config& config, int fallback) {
    const auto range = config.get<int64_t>("accel_range_g", fallback);
    if (range < 0 || range > 8 || !valid_accel_range_g(static_cast<int>(range))) {
        throw diddy::ConfigError("config [" + config.section() + "] accel_range_g = " + std::to_string(range) +
                                 ": expected 2, 4 or 8 (the MMA8452Q's ranges, in g) or 0 (no quantisation); fix the "
                                 "value in the host's config file");
    }
    return static_cast<int>(range);
}

}  // namespace

void sensor_profile_from_config(const diddy::Config& config, SimulatorSettings& settings) {
    // get_choice refuses a name it does not list with the names it does.
    apply_sensor_profile(settings, config.get_choice("sensors", "clean", {"clean", "xloborg"}));
    SensorProfile& profile = settings.sensors;

    profile.accel_range_g = accel_range_g(config, profile.accel_range_g);
    profile.accel_noise_density_ug =
        config.get<double>("accel_noise_density_ug", profile.accel_noise_density_ug, diddy::at_least(0.0));
    if (config.contains("accel_rate_hz")) {
        profile.accel_rate_hz = config.get<double>("accel_rate_hz", settings.sensor_rate_hz, diddy::above(0.0));
    }
    profile.accel_zero_g_offset_sd_mg =
        vector(config, "accel_zero_g_offset_sd_mg", profile.accel_zero_g_offset_sd_mg, diddy::at_least(0.0));
    // A magnitude: the sign is drawn per axis and run.
    profile.accel_offset_tempco_mg_per_c =
        config.get<double>("accel_offset_tempco_mg_per_c", profile.accel_offset_tempco_mg_per_c, diddy::at_least(0.0));

    // A mounting error, not a ramp: beyond 10 degrees give tilt_deg.
    profile.tilt_sd_deg = config.get<double>("tilt_sd_deg", profile.tilt_sd_deg, diddy::between(0.0, 10.0));
    if (config.contains("tilt_deg")) {
        const auto tilt = config.get_array<2>("tilt_deg", {0.0, 0.0}, diddy::between(-45.0, 45.0));
        profile.tilt = Tilt{tilt[0], tilt[1]};
    }

    profile.mag_resolution_ut = config.get<double>("mag_resolution_ut", profile.mag_resolution_ut, diddy::at_least(0.0));
    profile.mag_range_ut = config.get<double>("mag_range_ut", profile.mag_range_ut, diddy::at_least(0.0));
    profile.mag_hard_iron_sd_ut =
        config.get<double>("mag_hard_iron_sd_ut", profile.mag_hard_iron_sd_ut, diddy::at_least(0.0));
    if (config.contains("mag_hard_iron_ut")) {
        profile.mag_hard_iron_ut = vector(config, "mag_hard_iron_ut", Eigen::Vector3d::Zero());
    }
    profile.motor_field_ut = config.get<double>("motor_field_ut", profile.motor_field_ut, diddy::at_least(0.0));

    // At most 0.2, so that a drawn factor stays far from 0 (5 standard deviations).
    profile.motor_speed_sd = config.get<double>("motor_speed_sd", profile.motor_speed_sd, diddy::between(0.0, 0.2));
    if (config.contains("motor_speed_factors")) {
        const auto factors =
            config.get_array<2>("motor_speed_factors", {1.0, 1.0}, diddy::Range{0.0, 2.0, false, true});
        profile.motor_speed_factors = SpeedFactors{factors[0], factors[1]};
    }
}

}  // namespace diddy::simulator
