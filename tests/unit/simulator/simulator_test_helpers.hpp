#pragma once
// What several simulator tests build alike: noisy settings and faults, and a config's refusal.

#include "fault_schedule.hpp"
#include "settings_from_config.hpp"
#include "simulator_settings.hpp"

#include <string>

namespace diddy::simulator::test {

// Both sensors with noise and a bias, no dropout.
inline SimulatorSettings noisy_settings() {
    SimulatorSettings settings;
    settings.magnetometer = {0.5, Eigen::Vector3d(1.0, 0.0, -1.0), 0.0};
    settings.accelerometer = {0.02, Eigen::Vector3d(0.0, 0.01, 0.0), 0.0};
    settings.seed = 7;
    return settings;
}

// value: a noise's standard deviation or a drain's volts per second.
inline Fault make_fault(double at_s, const std::string& sensor, FaultKind kind, double value = 0.0) {
    Fault made;
    made.at_s = at_s;
    made.sensor = sensor;
    made.kind = kind;
    made.value = value;
    return made;
}

inline Fault make_bias(double at_s, const std::string& sensor, const Eigen::Vector3d& bias) {
    Fault made = make_fault(at_s, sensor, FaultKind::bias);
    made.bias = bias;
    return made;
}

// Why a [simulator] table of `toml` is refused, or "accepted".
inline std::string refusal(const std::string& toml) {
    try {
        settings_from_config(diddy::Config("simulator", toml::parse(toml)));
    } catch (const diddy::ConfigError& error) {
        return error.what();
    }
    return "accepted";
}

}  // namespace diddy::simulator::test
