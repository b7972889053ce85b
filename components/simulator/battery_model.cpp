#include "battery_model.hpp"

#include <algorithm>
#include <cmath>

namespace diddy::simulator {

const Charger* BatteryLoad::charger_at(double x_m, double y_m) const {
    for (const Charger& charger : chargers) {
        if (std::hypot(charger.x_m - x_m, charger.y_m - y_m) <= charger_reach_m) return &charger;
    }
    return nullptr;
}

void BatteryModel::step(EnginePower power, double x_m, double y_m, double closed_volts, double step_s) {
    double offset = offset_volts_ - load_.motor_drain_v_per_s * mean_power_fraction(power) * step_s;
    // Never below 0, also where the closed form falls under an offset already drained: a flat
    // battery charges again from 0, as the closed form's own segments do.
    if (offset < 0.0) offset = std::min(0.0, std::max(offset, -closed_volts));
    if (load_.charger_at(x_m, y_m) != nullptr) {
        offset = std::max(offset, std::min(offset + load_.charge_v_per_s * step_s, load_.full_volts - closed_volts));
    }
    offset_volts_ = offset;
}

}  // namespace diddy::simulator
