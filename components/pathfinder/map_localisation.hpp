#pragma once
// Localisation against the map: with a map and the fused estimator, every range reading with an
// echo is a measurement of the pose. The map says what the sensor should read where the estimate
// stands (expected_range.hpp); the difference corrects the position and the bearing, as the
// compass corrects the bearing. Without it, the estimate drifts with the wheels' slip and the
// compass's error (some 0.14 m sideways in 15 m); with it, the walls hold it.
//
// A reading the map does not explain is refused: something not on the map stands nearer (another
// robot, a person, a box), or the estimate is already too far off for the wall it saw to be the
// one the map has there. The test is the innovation's: beyond gate_sd standard deviations of
// what the filter and the sensor's noise allow, it is not used. A refused reading further than
// the map's wall is told apart: nothing in the way makes a wall look further, so it says the
// estimate is off, and enough of them in a row widen it again (relocalise.hpp). A reading without an echo says
// only that nothing was near, which a glancing wall also gives: it is not used either.
//
// A reading joins the first sensor group at or after its utime, and is applied after that
// group's step (the pathfinder keeps it with the group in its history, so that a late sample's
// replay applies it again): where it is used does not depend on which message came first.

#include "expected_range.hpp"
#include "fused_estimator.hpp"
#include "range_observation.hpp"

#include "occupancy_grid.hpp"  // diddy::map's

#include <cstdint>
#include <string>
#include <vector>

namespace diddy::pathfinder {

// An estimate found off the map (relocalise.hpp): `relocalise_after_refusals`, `relocalise_step_m`.
struct RelocaliseSettings {
    int after_refusals = 8;  // a sensor's refused in a row, on two sensors or more, most of one's further than the map; 0: never
    double step_m = 0.02;    // each refusal after that adds step_m squared to the position's variance
    double limit_m = 0.2;    // up to this standard deviation: more lets in a shelf end 0.5 m off for the one it saw
};

struct MapLocalisationSettings {
    bool enabled = true;        // with a map and the fused estimator: [pathfinder] localise
    double range_sd_m = 0.03;   // the sensor's noise, the map's 5 cm cells, the reading's age
    double gate_sd = 3.0;       // innovations beyond this many standard deviations: refused
    double min_range_m = 0.05;  // nearer: about the HC-SR04's minimum range (2 cm), which says no distance
    ExpectedRangeSettings expected;
    RelocaliseSettings relocalise;
};

struct TimedRange {
    int64_t utime = 0;
    std::string sensor;  // with the utime, the order readings are applied in: the same however they came
    RangeMeasurement measurement;
    bool counted = false;  // its outcome is in the counts (a replay applies it again, uncounted)
};

// By utime, then by sensor: the order in which a group's readings are applied.
bool applied_before(const TimedRange& a, const TimedRange& b);
// Into `ranges` (kept in that order) at its place; returns whether it went last.
bool insert_in_order(std::vector<TimedRange>& ranges, TimedRange range);

enum class RangeFix {
    used,
    no_echo,          // nothing heard, or nearer than the minimum range: says no distance
    bearing_unknown,  // before the compass's first bearing
    refused,          // nearer than the map's wall, beyond the gate, or no wall near enough:
                      // something not on the map may stand nearer
    contradicts,      // further than the map's wall, beyond the gate: nothing standing in the
                      // way explains it; the estimate (or the map) is off
};

// One reading against the filter and the map.
RangeFix localise(FusedEstimator& filter, const map::OccupancyGrid& map, const RangeMeasurement& reading,
                  const MapLocalisationSettings& settings);

// How many readings of each outcome, for the pathfinder's log.
struct RangeFixCounts {
    int64_t used = 0;
    int64_t refused = 0;      // refused and contradicts
    int64_t relocalised = 0;  // times the estimate was found off the map (relocalise.hpp)
    int64_t too_late = 0;     // older than every group the history keeps
    void count(RangeFix fix);
};

}  // namespace diddy::pathfinder
