#pragma once
// A motor driver's keys (the same for both boards; docs/hardware.md lists them):
//   motor1 = "right", motor2 = "-left"    which side each output drives, "-" inverted
//   power_limit = 0.5                     the largest output, 0..1 (6 V motors on a 12 V pack: 0.5)
//   slew_per_s = 10.0                     output change per second, 0 = unlimited
//   deadman_ms = 250                      no DIDDY_ENGINE_POWER for this long: motors off
//   control_period_ms = 10, refresh_ms = 100, check_period_ms = 1000
//   retry_first_ms = 100, retry_max_ms = 2000

#include "motor_control/motor_settings.hpp"

#include <diddy/config.hpp>

namespace diddy::hw {

MotorSettings motor_settings_from_config(const Config& config);

}  // namespace diddy::hw
