#include "engine_power.hpp"

#include <algorithm>
#include <cstdlib>

namespace diddy::simulator {

ClampedPower clamp_power(int left_percent, int right_percent) {
    const int left = std::clamp(left_percent, -max_power_percent, max_power_percent);
    const int right = std::clamp(right_percent, -max_power_percent, max_power_percent);
    return {{left, right}, left != left_percent || right != right_percent};
}

Motion classify(EnginePower power) {
    const int full = max_power_percent;
    if (power == EnginePower{full, full}) return Motion::forward;
    if (power == EnginePower{0, 0}) return Motion::brake;
    if (power == EnginePower{-full, full}) return Motion::rotate_left;
    if (power == EnginePower{full, -full}) return Motion::rotate_right;
    return Motion::differential;
}

double mean_power_fraction(EnginePower power) {
    return (std::abs(power.left_percent) + std::abs(power.right_percent)) / (2.0 * max_power_percent);
}

}  // namespace diddy::simulator
