#include "dead_reckoning.hpp"

#include "angles.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace diddy::pathfinder {

DeadReckoning::DeadReckoning(const StartPose& start) {
    estimate_.x = start.x;
    estimate_.y = start.y;
    estimate_.bearing_deg = wrap_bearing_deg(start.bearing_deg);
}

void DeadReckoning::apply(const Sample& group, bool reversing) {
    // Groups come in utime order; a repeated utime (ungrouped mode) moves nothing.
    double dt_s = 0.0;
    if (last_utime_ && group.utime > *last_utime_) {
        dt_s = static_cast<double>(group.utime - *last_utime_) / 1e6;
    }
    if (group.bearing_deg) {
        estimate_.bearing_deg = wrap_bearing_deg(*group.bearing_deg);
    }
    if (group.acceleration_x_mps2) {
        estimate_.acceleration_mps2 = *group.acceleration_x_mps2;
    }

    const double velocity_before = estimate_.velocity_mps;
    const double integrated = velocity_before + estimate_.acceleration_mps2 * dt_s;
    const bool backwards = reversing || velocity_before < 0.0;
    const double velocity_after = backwards ? std::min(0.0, integrated) : std::max(0.0, integrated);
    const double distance_m = (velocity_before + velocity_after) / 2.0 * dt_s;
    const double bearing_rad = estimate_.bearing_deg * std::numbers::pi / 180.0;
    // Compass convention: bearing 0 is +y (north), 90 is +x (east).
    estimate_.x += distance_m * std::sin(bearing_rad);
    estimate_.y += distance_m * std::cos(bearing_rad);
    estimate_.velocity_mps = velocity_after;
    last_utime_ = group.utime;
}

void DeadReckoning::restore(const Estimate& estimate, std::optional<int64_t> last_utime) {
    estimate_ = estimate;
    estimate_.bearing_deg = wrap_bearing_deg(estimate.bearing_deg);
    last_utime_ = last_utime;
}

}  // namespace diddy::pathfinder
