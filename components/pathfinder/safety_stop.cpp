#include "safety_stop.hpp"

#include "angles.hpp"
#include "text.hpp"

#include <cmath>
#include <limits>

namespace diddy::pathfinder {

void SafetyStop::observe(const std::string& sensor, int64_t utime, const RangeMeasurement& measurement) {
    Sighting& sighting = newest_[sensor];
    if (utime >= sighting.utime) sighting = {utime, measurement};
}

std::optional<Echo> SafetyStop::nearest(int64_t utime, Facing facing, double within_m, double reach_m) const {
    std::optional<Echo> found;
    for (const auto& [sensor, sighting] : newest_) {
        const RangeMeasurement& m = sighting.measurement;
        if (!m.echo || m.range_m >= within_m) continue;
        const double off_axis = facing == Facing::ahead ? m.mount_yaw_deg : wrap_turn_deg(m.mount_yaw_deg - 180.0);
        if (std::abs(off_axis) > settings_.ahead_within_deg) continue;
        if (std::abs(utime - sighting.utime) > settings_.fresh_for_us) continue;
        if (m.mount_x_m + m.range_m > reach_m) continue;
        if (!found || m.range_m < found->range_m) found = Echo{sensor, m.range_m, m.mount_x_m};
    }
    return found;
}

std::optional<std::string> SafetyStop::why_stop(int64_t utime, double to_go_m) const {
    if (settings_.stop_within_m <= 0.0) return std::nullopt;
    const auto echo = nearest(utime, Facing::ahead, settings_.stop_within_m, to_go_m + settings_.stop_within_m);
    if (!echo) return std::nullopt;
    return echo->sensor + " reads " + number_text(echo->range_m) + " m ahead (safety_stop_m " +
           number_text(settings_.stop_within_m) + ")";
}

std::optional<std::string> SafetyStop::why_stop_reversing(int64_t utime) const {
    if (settings_.stop_within_m <= 0.0) return std::nullopt;
    const auto echo = nearest(utime, Facing::behind, settings_.stop_within_m, std::numeric_limits<double>::infinity());
    if (!echo) return std::nullopt;
    return echo->sensor + " reads " + number_text(echo->range_m) + " m behind (safety_stop_m " +
           number_text(settings_.stop_within_m) + ")";
}

std::optional<std::string> SafetyStop::why_stop_turning(int64_t utime, double turning_radius_m) const {
    if (settings_.stop_within_m <= 0.0) return std::nullopt;
    const auto echo = nearest(utime, Facing::ahead, std::numeric_limits<double>::infinity(), turning_radius_m);
    if (!echo) return std::nullopt;
    return echo->sensor + " reads " + number_text(echo->range_m) + " m ahead, too near to turn in place (" +
           number_text(echo->mount_x_m + echo->range_m) + " m from the centre; its corners reach " +
           number_text(std::round(turning_radius_m * 1000.0) / 1000.0) + " m)";
}

std::optional<Echo> SafetyStop::nearest_ahead(int64_t utime) const {
    const double anywhere = std::numeric_limits<double>::infinity();
    return nearest(utime, Facing::ahead, anywhere, anywhere);
}

}  // namespace diddy::pathfinder
