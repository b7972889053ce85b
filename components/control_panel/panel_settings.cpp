#include "panel_settings.hpp"

namespace diddy::panel {

PanelSettings settings_from_config(const Config& config) {
    PanelSettings settings;
    settings.bind = config.get<std::string>("bind", settings.bind);
    if (settings.bind.empty()) {
        throw ConfigError("bind = \"\": give the address to listen on, \"127.0.0.1\" (this machine only) or \"0.0.0.0\" (every network)");
    }
    settings.port = static_cast<int>(config.get<int64_t>("port", settings.port, between(1, 65535)));
    settings.update_rate_hz = config.get<double>("update_rate_hz", settings.update_rate_hz, between(1.0, 100.0));
    settings.quiet_after = std::chrono::milliseconds(config.get<int64_t>("quiet_after_ms", 1000, duration_ms()));
    settings.max_clients = static_cast<int>(config.get<int64_t>("max_clients", settings.max_clients, between(1, 256)));
    settings.token_file = config.get<std::string>("token_file", "");
    settings.request_timeout =
        std::chrono::milliseconds(config.get<int64_t>("request_timeout_ms", 3000, between(1, 60'000)));
    settings.arena.min_x = config.get<double>("arena_min_x", settings.arena.min_x);
    settings.arena.min_y = config.get<double>("arena_min_y", settings.arena.min_y);
    settings.arena.max_x = config.get<double>("arena_max_x", settings.arena.max_x, above(settings.arena.min_x));
    settings.arena.max_y = config.get<double>("arena_max_y", settings.arena.max_y, above(settings.arena.min_y));
    settings.component_dirs = config.get_strings("component_dirs", {});
    return settings;
}

}  // namespace diddy::panel
