#include "settings_from_config.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <sstream>
#include <string>

namespace diddy::simulator {
namespace {

class Reader {
public:
    explicit Reader(const diddy::Config& config) : config_(config) {}

    double number(const std::string& key, double fallback) const { return config_.get<double>(key, fallback); }
    int64_t integer(const std::string& key, int64_t fallback) const { return config_.get<int64_t>(key, fallback); }
    std::string text(const std::string& key, std::string fallback) const {
        return config_.get<std::string>(key, std::move(fallback));
    }
    Eigen::Vector3d vector(const std::string& key, const Eigen::Vector3d& fallback) const {
        const auto values = config_.get_array<3>(key, {fallback.x(), fallback.y(), fallback.z()});
        return {values[0], values[1], values[2]};
    }

    template <class T>
    void require(bool fits, const std::string& key, T value, const std::string& what) const {
        if (!fits) {
            std::ostringstream message;
            message << "config [" << config_.section() << "] " << key << " = " << value << ": " << what
                    << "; fix the value in the host's config file";
            throw diddy::ConfigError(message.str());
        }
    }

    NoiseParameters noise(const std::string& prefix, const std::string& unit) const {
        NoiseParameters noise;
        noise.stddev = number(prefix + "_noise_" + unit, 0.0);
        noise.bias = vector(prefix + "_bias_" + unit, Eigen::Vector3d::Zero());
        noise.dropout = number(prefix + "_dropout", 0.0);
        require(noise.stddev >= 0.0, prefix + "_noise_" + unit, noise.stddev,
                "must be 0 or more (a standard deviation)");
        require(noise.dropout >= 0.0 && noise.dropout < 1.0, prefix + "_dropout", noise.dropout,
                "must be a probability from 0 up to, not including, 1");
        return noise;
    }

private:
    const diddy::Config& config_;
};

const char* const known_keys[] = {
    "start_x", "start_y", "start_bearing_deg", "acceleration_mps2", "braking_mps2", "top_speed_mps",
    "rotation_dps", "track_width_m", "step_ms", "sensor_rate_hz", "earth_field_ut", "mag_noise_ut",
    "mag_bias_ut", "mag_dropout", "accel_noise_mps2", "accel_bias_mps2", "accel_dropout", "seed",
    "battery_volts", "temperature_c", "start_utime", "rate", "lockstep_timeout_ms", "lockstep_poll_ms",
    "latency_report_path",
};

}  // namespace

std::vector<std::string> unknown_keys(const diddy::Config& config) {
    std::vector<std::string> unknown;
    for (const auto& [key, value] : config.table()) {
        if (std::find(std::begin(known_keys), std::end(known_keys), key.str()) == std::end(known_keys)) {
            unknown.emplace_back(key.str());
        }
    }
    return unknown;
}

SimulatorSettings settings_from_config(const diddy::Config& config) {
    const Reader read(config);
    SimulatorSettings settings;

    settings.start.x_m = read.number("start_x", settings.start.x_m);
    settings.start.y_m = read.number("start_y", settings.start.y_m);
    settings.start.bearing_deg = read.number("start_bearing_deg", settings.start.bearing_deg);
    read.require(std::isfinite(settings.start.x_m), "start_x", settings.start.x_m, "must be a finite number");
    read.require(std::isfinite(settings.start.y_m), "start_y", settings.start.y_m, "must be a finite number");
    read.require(std::isfinite(settings.start.bearing_deg), "start_bearing_deg", settings.start.bearing_deg,
                 "must be a finite number");

    DynamicsParameters& dynamics = settings.dynamics;
    dynamics.acceleration_mps2 = read.number("acceleration_mps2", dynamics.acceleration_mps2);
    dynamics.braking_mps2 = read.number("braking_mps2", dynamics.braking_mps2);
    dynamics.top_speed_mps = read.number("top_speed_mps", dynamics.top_speed_mps);
    dynamics.rotation_dps = read.number("rotation_dps", dynamics.rotation_dps);
    dynamics.track_width_m = read.number("track_width_m", dynamics.track_width_m);
    read.require(dynamics.acceleration_mps2 > 0.0, "acceleration_mps2", dynamics.acceleration_mps2,
                 "must be more than 0");
    read.require(dynamics.braking_mps2 > 0.0, "braking_mps2", dynamics.braking_mps2,
                 "must be more than 0 (a magnitude: the thesis's -0.04 is braking_mps2 = 0.04)");
    read.require(dynamics.top_speed_mps >= 0.0, "top_speed_mps", dynamics.top_speed_mps, "must be 0 or more");
    read.require(dynamics.rotation_dps >= 0.0, "rotation_dps", dynamics.rotation_dps, "must be 0 or more");
    read.require(dynamics.track_width_m > 0.0, "track_width_m", dynamics.track_width_m, "must be more than 0");

    settings.step_ms = read.integer("step_ms", settings.step_ms);
    read.require(settings.step_ms > 0, "step_ms", settings.step_ms, "must be 1 or more");
    settings.sensor_rate_hz = read.number("sensor_rate_hz", settings.sensor_rate_hz);
    read.require(settings.sensor_rate_hz > 0.0, "sensor_rate_hz", settings.sensor_rate_hz, "must be more than 0");

    settings.earth_field_ut = read.vector("earth_field_ut", settings.earth_field_ut);
    read.require(settings.earth_field_ut.allFinite(), "earth_field_ut", settings.earth_field_ut.transpose(),
                 "must be three finite numbers [east, north, up]");
    settings.magnetometer = read.noise("mag", "ut");
    settings.accelerometer = read.noise("accel", "mps2");
    settings.seed = static_cast<uint64_t>(read.integer("seed", static_cast<int64_t>(settings.seed)));
    settings.battery_volts = read.number("battery_volts", settings.battery_volts);
    settings.temperature_c = read.number("temperature_c", settings.temperature_c);

    settings.start_utime = read.integer("start_utime", settings.start_utime);
    read.require(settings.start_utime >= 0, "start_utime", settings.start_utime, "must be 0 or more");
    settings.rate = read.number("rate", settings.rate);
    read.require(settings.rate >= 0.0, "rate", settings.rate,
                 "must be 0 (lockstep) or more (sim seconds per wall second)");
    settings.lockstep_timeout_ms = read.integer("lockstep_timeout_ms", settings.lockstep_timeout_ms);
    read.require(settings.lockstep_timeout_ms > 0, "lockstep_timeout_ms", settings.lockstep_timeout_ms,
                 "must be 1 or more");
    settings.lockstep_poll_ms = read.integer("lockstep_poll_ms", settings.lockstep_poll_ms);
    read.require(settings.lockstep_poll_ms > 0, "lockstep_poll_ms", settings.lockstep_poll_ms, "must be 1 or more");
    settings.latency_report_path = read.text("latency_report_path", settings.latency_report_path);
    return settings;
}

}  // namespace diddy::simulator
