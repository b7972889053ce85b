#pragma once
// Reads the simulator's settings from its config table; a wrong type or a value out of range
// throws diddy::ConfigError naming the key, the value and what it should be.

#include "simulator_settings.hpp"

#include <diddy/config.hpp>

#include <string>
#include <vector>

namespace diddy::simulator {

SimulatorSettings settings_from_config(const diddy::Config& config);

// Keys in the table that the simulator does not read: most likely typos, worth a warning.
std::vector<std::string> unknown_keys(const diddy::Config& config);

}  // namespace diddy::simulator
