#pragma once
// Reads the adaptation component's table: its keys ([adaptation] in docs/configuration.md),
// its [NAME.modes] and its [[NAME.rule]] tables (the language: docs/adaptation.md).
//
// Everything that can be checked without the bus is checked here, and a mistake throws
// ConfigError naming the rule, the value and the fix: an unknown key (with its file and line),
// channel, field, mode or action, a rule that would stop the adaptation component itself.
// Hosts and instances are checked when their host reports (adaptation_component.cpp).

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
