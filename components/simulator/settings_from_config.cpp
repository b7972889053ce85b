#include "settings_from_config.hpp"

#include <string>

namespace diddy::simulator {
namespace {

Eigen::Vector3d vector(const diddy::Config& config, const std::string& key, const Eigen::Vector3d& fallback) {
    const auto values = config.get_array<3>(key, {fallback.x(), fallback.y(), fallback.z()});
    return {values[0], values[1], values[2]};
}

NoiseParameters noise(const diddy::Config& config, const std::string& prefix, const std::string& unit) {
    NoiseParameters noise;
    noise.stddev = config.get<double>(prefix + "_noise_" + unit, 0.0, diddy::at_least(0.0));  // a standard deviation
    noise.bias = vector(config, prefix + "_bias_" + unit, Eigen::Vector3d::Zero());
    // A probability up to, not including, 1: a sensor that never reports is not a model.
    noise.dropout = config.get<double>(prefix + "_dropout", 0.0, diddy::Range{0.0, 1.0, true, false});
    return noise;
}

}  // namespace

SimulatorSettings settings_from_config(const diddy::Config& config) {
    SimulatorSettings settings;
    settings.start.x_m = config.get<double>("start_x", settings.start.x_m);
    settings.start.y_m = config.get<double>("start_y", settings.start.y_m);
    settings.start.bearing_deg = config.get<double>("start_bearing_deg", settings.start.bearing_deg);

    DynamicsParameters& dynamics = settings.dynamics;
    dynamics.acceleration_mps2 = config.get<double>("acceleration_mps2", dynamics.acceleration_mps2, diddy::above(0.0));
    // A magnitude: the thesis's -0.04 is braking_mps2 = 0.04.
    dynamics.braking_mps2 = config.get<double>("braking_mps2", dynamics.braking_mps2, diddy::above(0.0));
    dynamics.top_speed_mps = config.get<double>("top_speed_mps", dynamics.top_speed_mps, diddy::at_least(0.0));
    dynamics.rotation_dps = config.get<double>("rotation_dps", dynamics.rotation_dps, diddy::at_least(0.0));
    dynamics.track_width_m = config.get<double>("track_width_m", dynamics.track_width_m, diddy::above(0.0));

    settings.step_ms = config.get<int64_t>("step_ms", settings.step_ms, diddy::duration_ms());
    settings.sensor_rate_hz = config.get<double>("sensor_rate_hz", settings.sensor_rate_hz, diddy::above(0.0));

    settings.earth_field_ut = vector(config, "earth_field_ut", settings.earth_field_ut);  // [east, north, up]
    settings.magnetometer = noise(config, "mag", "ut");
    settings.accelerometer = noise(config, "accel", "mps2");
    settings.seed = static_cast<uint64_t>(config.get<int64_t>("seed", static_cast<int64_t>(settings.seed)));
    settings.battery_volts = config.get<double>("battery_volts", settings.battery_volts);
    settings.temperature_c = config.get<double>("temperature_c", settings.temperature_c);

    settings.start_utime = config.get<int64_t>("start_utime", settings.start_utime, diddy::between(0, 1e15));
    // 0 is lockstep; above it, sim seconds per wall second.
    settings.rate = config.get<double>("rate", settings.rate, diddy::at_least(0.0));
    settings.lockstep_timeout_ms =
        config.get<int64_t>("lockstep_timeout_ms", settings.lockstep_timeout_ms, diddy::duration_ms());
    settings.lockstep_poll_ms = config.get<int64_t>("lockstep_poll_ms", settings.lockstep_poll_ms, diddy::duration_ms());
    settings.latency_report_path = config.get<std::string>("latency_report_path", settings.latency_report_path);
    return settings;
}

}  // namespace diddy::simulator
