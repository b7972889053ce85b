#include "map_localisation.hpp"

#include <algorithm>
#include <cmath>

namespace diddy::pathfinder {
namespace {

// A wall this much further than the reading could still be the one heard, within the gate (and
// half a metre more for the bearing's share): the rays go no further.
double reach(const RangeMeasurement& reading, const FusedEstimator& filter, const MapLocalisationSettings& settings) {
    const auto& p = filter.covariance();
    const double position_sd = std::sqrt(std::max(0.0, p(FusedEstimator::px, FusedEstimator::px)) +
                                         std::max(0.0, p(FusedEstimator::py, FusedEstimator::py)));
    return reading.range_m + settings.gate_sd * (settings.range_sd_m + position_sd) + 0.5;
}

}  // namespace

RangeFix localise(FusedEstimator& filter, const map::OccupancyGrid& map, const RangeMeasurement& reading,
                  const MapLocalisationSettings& settings) {
    if (!reading.echo || reading.range_m < settings.min_range_m) return RangeFix::no_echo;
    if (!filter.bearing_known()) return RangeFix::bearing_unknown;
    const auto expected = expected_range(map, filter.estimate(), reading, reach(reading, filter, settings),
                                         settings.expected);
    if (!expected) return RangeFix::refused;  // no wall of the map as near as it heard one
    if (filter.update_range(expected->range_m, expected->per_pose, reading.range_m, settings.range_sd_m,
                            settings.gate_sd)) {
        return RangeFix::used;
    }
    return reading.range_m > expected->range_m ? RangeFix::contradicts : RangeFix::refused;
}

bool applied_before(const TimedRange& a, const TimedRange& b) {
    return a.utime != b.utime ? a.utime < b.utime : a.sensor < b.sensor;
}

bool insert_in_order(std::vector<TimedRange>& ranges, TimedRange range) {
    const auto at = std::upper_bound(ranges.begin(), ranges.end(), range, applied_before);
    const bool last = at == ranges.end();
    ranges.insert(at, std::move(range));
    return last;
}

void RangeFixCounts::count(RangeFix fix) {
    if (fix == RangeFix::used) ++used;
    if (fix == RangeFix::refused || fix == RangeFix::contradicts) ++refused;
}

}  // namespace diddy::pathfinder
