#pragma once
// Reads a motor driver's keys, the same for both boards: [thunderborg] and [picoborg_rev] in
// docs/configuration.md.

#include "motor_control/motor_settings.hpp"

#include <diddy/config.hpp>

namespace diddy::hw {

MotorSettings motor_settings_from_config(const Config& config);

}  // namespace diddy::hw
