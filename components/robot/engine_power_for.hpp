#pragma once
// The robot's power mapping: a movement state's engine power (diddy/movement_power.hpp, thesis
// Figure 8.51) scaled by the lower of power_percent and the power limit, rounded to whole
// percent. The component and the benchmark's in-process loop (bench/limit) take it from here.

#include <cstdint>

namespace diddy::robot {

inline constexpr double default_power_percent = 100.0;  // [robot] power_percent

struct ScaledPower {
    int16_t left = 0, right = 0;  // percent
    bool known_state = true;      // false: not one of the five movement states, engines off
};

ScaledPower engine_power_for(int8_t movement_state, double power_percent, double limit_percent);

}  // namespace diddy::robot
