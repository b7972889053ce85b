#include "dispatcher_config.hpp"

#include <fmt/format.h>

namespace diddy::dispatch {

DispatcherSettings dispatcher_settings_from_config(const Config& config) {
    DispatcherSettings settings;
    settings.speed_mps = config.get<double>("speed_mps", settings.speed_mps, between(0.005, 5.0));
    settings.loading_us = config.get<int64_t>("loading_ms", settings.loading_us / 1000, between(0, 3'600'000)) * 1000;
    settings.unloading_us =
        config.get<int64_t>("unloading_ms", settings.unloading_us / 1000, between(0, 3'600'000)) * 1000;
    settings.queue_depth = static_cast<int>(config.get<int64_t>("queue_depth", settings.queue_depth, between(1, 100)));
    settings.retry_us = config.get<int64_t>("retry_ms", settings.retry_us / 1000, duration_ms()) * 1000;
    settings.tick_us = config.get<int64_t>("tick_ms", settings.tick_us / 1000, between(10, 10'000)) * 1000;
    settings.low_battery_volts = config.get<double>("low_battery_volts", settings.low_battery_volts, between(0.0, 100.0));
    settings.charged_volts = config.get<double>("charged_volts", settings.charged_volts, between(0.0, 100.0));
    if (settings.charged_volts <= settings.low_battery_volts) {
        throw ConfigError(fmt::format("[{}] charged_volts = {} is not above low_battery_volts = {}: a robot would "
                                      "leave the charger as low as it came; make charged_volts the larger",
                                      config.section(), settings.charged_volts, settings.low_battery_volts));
    }
    settings.charge_v_per_s = config.get<double>("charge_v_per_s", settings.charge_v_per_s, between(1e-6, 100.0));
    return settings;
}

}  // namespace diddy::dispatch
