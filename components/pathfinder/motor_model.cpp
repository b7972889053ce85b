#include "motor_model.hpp"

#include <algorithm>

namespace diddy::pathfinder {

MotorTargets MotorModel::targets(const CommandedPower& power) const {
    // A negative common part drives backwards at the same speed; the curves are of magnitudes.
    return {settings_.speed_mps.at(power.common_percent()), settings_.rotation_dps.at(power.differential_percent())};
}

ModelAcceleration MotorModel::acceleration(double speed_mps, double target_mps) const {
    const double lag = (target_mps - speed_mps) / settings_.time_constant_s;
    // Speeding up (away from 0) is limited by the acceleration, slowing down by the braking.
    const bool speeding_up = (target_mps >= 0.0) ? target_mps > speed_mps && speed_mps >= 0.0
                                                 : target_mps < speed_mps && speed_mps <= 0.0;
    const double limit = speeding_up ? settings_.acceleration_mps2 : settings_.braking_mps2;
    if (lag > limit) return {limit, 0.0, false};
    if (lag < -limit) return {-limit, 0.0, false};
    return {lag, -1.0 / settings_.time_constant_s, true};
}

}  // namespace diddy::pathfinder
