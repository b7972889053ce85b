#include "motor_control/power_ramp.hpp"

#include <algorithm>

namespace diddy::hw {

double PowerRamp::step(double current, double target, double dt_s) const {
    if (slew_per_s_ <= 0.0 || target == 0.0) return target;
    const double most = slew_per_s_ * std::max(0.0, dt_s);
    return std::clamp(target, current - most, current + most);
}

}  // namespace diddy::hw
