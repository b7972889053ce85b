#pragma once
// [traffic] (docs/configuration.md) as TrafficSettings; a mistake throws ConfigError with the fix.

#include "traffic_settings.hpp"

#include <diddy/config.hpp>

namespace diddy::traffic {

TrafficSettings traffic_settings_from_config(const Config& config);

}  // namespace diddy::traffic
