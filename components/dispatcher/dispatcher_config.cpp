#include "dispatcher_config.hpp"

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
    return settings;
}

}  // namespace diddy::dispatch
