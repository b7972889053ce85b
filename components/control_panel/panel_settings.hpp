#pragma once
// The control panel's config ([control_panel], or the section of its instance name): the
// keys are in docs/configuration.md, the token in docs/control-panel.md.

#include "arena_bounds.hpp"

#include <diddy/config.hpp>

#include <chrono>
#include <string>
#include <vector>

namespace diddy::panel {

struct PanelSettings {
    std::string bind = "127.0.0.1";
    int port = 8080;
    double update_rate_hz = 30.0;
    std::chrono::milliseconds quiet_after{1000};
    int max_clients = 32;
    std::string token_file;  // "" = a random token at every start
    std::chrono::milliseconds request_timeout{3000};
    ArenaBounds arena;
    std::vector<std::string> component_dirs;
};

// Throws diddy::ConfigError naming the key, the value and what is allowed.
PanelSettings settings_from_config(const Config& config);

}  // namespace diddy::panel
