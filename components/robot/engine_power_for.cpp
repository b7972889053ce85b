#include "engine_power_for.hpp"

#include <diddy/movement_power.hpp>

#include <algorithm>
#include <cmath>

namespace diddy::robot {

ScaledPower engine_power_for(int8_t movement_state, double power_percent, double limit_percent) {
    const auto power = diddy::movement_power(movement_state);
    if (!power) return {0, 0, false};
    const double cap = std::min(power_percent, limit_percent);
    const auto scaled = [cap](int percent) { return static_cast<int16_t>(std::lround(percent * cap / 100.0)); };
    return {scaled(power->first), scaled(power->second), true};
}

}  // namespace diddy::robot
