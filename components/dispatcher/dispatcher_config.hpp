#pragma once
// [dispatcher] (docs/configuration.md) as DispatcherSettings; a mistake throws ConfigError with the fix.

#include "dispatcher_settings.hpp"

#include <diddy/config.hpp>

namespace diddy::dispatch {

DispatcherSettings dispatcher_settings_from_config(const Config& config);

}  // namespace diddy::dispatch
