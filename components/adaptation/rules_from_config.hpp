#pragma once
// Reads the adaptation component's table:
//
//   [adaptation]
//   initial_mode = "normal"          dry_run = false          check_period_ms = 10
//   [adaptation.modes]
//   normal = ["magnetometer", "pathfinder", "robot"]
//   degraded = ["mag_b@sim", "pathfinder", "robot"]
//   [[adaptation.rule]]
//   name = "compass-fallback"
//   when = "DIDDY_RAW_MAG[sim_mag] silent 300 ms"     # or { all = [...] } / { any = [...] }
//   for_ms = 0    clear_when = "..."    clear_for_ms = 0    cooldown_ms = 0    max_fires = 0    per_s = 60
//   do = ["mode degraded"]            on_clear = ["mode normal"]
//
// Everything that can be checked without the bus is checked here, and a mistake throws
// ConfigError naming the rule, the value and the fix: an unknown key, channel, field, mode or
// action, a rule that would stop the adaptation component itself. Hosts and instances are
// checked when their host reports (adaptation_component.cpp).

#include "rules.hpp"

#include <diddy/config.hpp>

#include <string>

namespace diddy::adaptation {

// `self`: the adaptation component's own instance name, which no action may stop.
// A table with no rules and no initial_mode is no mistake (`diddy-host --load
// build/components/*.so` loads the adaptation without a config): it runs idle.
AdaptationSettings settings_from_config(const diddy::Config& config, const std::string& self);

// What an idle adaptation (no rules, no initial_mode) says once when it starts, with how to
// give it rules; "" when it has something to do. `section`: its config table's name.
std::string idle_notice(const AdaptationSettings& settings, const std::string& section);

}  // namespace diddy::adaptation
