#pragma once
// What a motor driver is configured with (motor_settings_from_config reads it from the
// component's table), with the DiddyBorg's defaults.

#include "motor_control/wiring.hpp"

#include <diddy/motor_deadman.hpp>

#include <cstdint>
#include <string>

namespace diddy::hw {

struct MotorSettings {
    MotorWiring motor1 = diddyborg_motor1;
    MotorWiring motor2 = diddyborg_motor2;
    // The largest output, 0..1: PiBorg's scripts run the 6 V motors from the 12 V pack at 0.5.
    double power_limit = 0.5;
    double slew_per_s = 10.0;           // output change per second (a reversal 0.5 to -0.5 in 0.1 s); 0 = unlimited
    int64_t deadman_us = motor_deadman_ms * 1000;  // no DIDDY_ENGINE_POWER for this long: motors off
    int64_t control_period_us = 10'000; // the tick: deadman, ramp, refresh, checks, retries (no I/O when idle)
    int64_t refresh_us = 100'000;       // resend the outputs at least this often (below the failsafe's motor_deadman_ms)
    int64_t check_period_us = 1'000'000;  // read back the failsafe (a reset board has it off) and the extras
    int64_t retry_first_us = 100'000;   // after an I/O error: the first retry, doubling to
    int64_t retry_max_us = 2'000'000;
};

}  // namespace diddy::hw
