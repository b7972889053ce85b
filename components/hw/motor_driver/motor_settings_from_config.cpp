#include "motor_settings_from_config.hpp"

namespace diddy::hw {
namespace {

MotorWiring wiring(const Config& config, const char* key, const char* fallback) {
    return *parse_wiring(config.get_choice(key, fallback, {"left", "right", "-left", "-right"}));
}

int64_t ms_key(const Config& config, const char* key, int64_t fallback) {
    return config.get<int64_t>(key, fallback, duration_ms()) * 1000;
}

}  // namespace

MotorSettings motor_settings_from_config(const Config& config) {
    MotorSettings settings;
    settings.motor1 = wiring(config, "motor1", "right");
    settings.motor2 = wiring(config, "motor2", "-left");
    if (settings.motor1.side == settings.motor2.side) {
        throw ConfigError("config [" + config.section() + "] motor1 = \"" + to_string(settings.motor1) +
                          "\" and motor2 = \"" + to_string(settings.motor2) +
                          "\" drive the same side: give one \"left\" and the other \"right\" (with \"-\" for the "
                          "side mounted the other way round); fix the value in the host's config file");
    }
    settings.power_limit = config.get<double>("power_limit", 0.5, between(0.0, 1.0));
    settings.slew_per_s = config.get<double>("slew_per_s", 10.0, at_least(0.0));
    settings.deadman_us = ms_key(config, "deadman_ms", motor_deadman_ms);
    settings.control_period_us = ms_key(config, "control_period_ms", 10);
    settings.refresh_us = ms_key(config, "refresh_ms", 100);
    settings.check_period_us = ms_key(config, "check_period_ms", 1000);
    settings.retry_first_us = ms_key(config, "retry_first_ms", 100);
    settings.retry_max_us = ms_key(config, "retry_max_ms", 2000);
    // The board's own failsafe stops the motors motor_deadman_ms after the last command: a
    // refresh any slower lets it cut in while the driver still wants them running.
    if (settings.refresh_us >= motor_deadman_ms * 1000) {
        throw ConfigError("config [" + config.section() + "] refresh_ms = " + std::to_string(settings.refresh_us / 1000) +
                          ": must be below the board's " + std::to_string(motor_deadman_ms) +
                          " ms comms failsafe; fix the value in the host's config file");
    }
    return settings;
}

}  // namespace diddy::hw
