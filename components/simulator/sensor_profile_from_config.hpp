#pragma once
// Reads `sensors` and the keys whose defaults it sets (sensor_profile.hpp) from the simulator's
// config table into `settings`: first the profile, then every key given, which overrides the
// profile's value, also with sensors = "clean", so one effect can be turned on alone. A wrong
// value throws diddy::ConfigError naming the key, the value and the fix.
//
// It sets the default of mag_noise_ut in settings.magnetometer.stddev; settings_from_config
// reads that key afterwards with the other noise keys.

#include "simulator_settings.hpp"

#include <diddy/config.hpp>

namespace diddy::simulator {

void sensor_profile_from_config(const diddy::Config& config, SimulatorSettings& settings);

}  // namespace diddy::simulator
