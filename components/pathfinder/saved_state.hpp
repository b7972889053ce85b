#pragma once
// What a reload hands from the old pathfinder to the new one, as JSON: the estimate, the
// route, the grouping position and the sensors' freshness, so that the robot keeps its
// position and its route across a reload.

#include "estimator.hpp"
#include "route.hpp"
#include "sensor_group.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace diddy::pathfinder {

struct SavedState {
    Estimate estimate;
    std::optional<int64_t> last_group_utime;         // the last group processed
    std::optional<SensorGroup> pending_group;        // a group still waiting for its other half
    std::vector<Waypoint> route;
    std::optional<int64_t> newest_measurement_utime; // for the stale-sensor check
    int64_t rejected_measurements = 0;
};

std::string to_json(const SavedState& state);
// Throws std::runtime_error saying what is wrong with the text.
SavedState saved_state_from_json(const std::string& text);

}  // namespace diddy::pathfinder
