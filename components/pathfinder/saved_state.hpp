#pragma once
// What a reload hands from the old pathfinder to the new one, as JSON: the estimate, the
// route, the grouping position, the sensors' freshness and the whiteboard cursor, so that the
// robot keeps its position and its route across a reload and no committed row is skipped or
// read twice. Versions 1 (before the cursor and the per-input freshness) and 2 (before the
// movement state and the standstill wait) are read too; version 3 (before the fused estimator) has no filter.

#include "estimate.hpp"
#include "fused_estimator.hpp"
#include "motor_model.hpp"
#include "movement_state.hpp"
#include "route.hpp"
#include "sample.hpp"
#include "sensor_watch.hpp"

#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace diddy::pathfinder {

// Where the pathfinder is in its whiteboard: the last measurement id it has read.
struct WhiteboardCursor {
    std::string whiteboard_id;  // the whiteboard's own id: a cursor means nothing in another file
    int64_t last_read_id = 0;
};

struct SavedState {
    Estimate estimate;
    std::optional<int64_t> last_group_utime;         // the last group processed
    std::deque<Sample> waiting_groups;               // groups still waiting for an input, oldest first
    std::vector<Waypoint> route;
    SensorWatch::State sensors;                      // for the silence check
    int64_t rejected_measurements = 0;
    std::optional<WhiteboardCursor> whiteboard;      // in whiteboard mode, once a commit was read
    MovementState movement_state = MovementState::stopped;  // what the navigator decided last
    std::optional<int64_t> quiet_since_utime;        // Standstill's wait
    std::optional<FusedEstimator::Saved> filter;     // the fused estimator's state and covariance
    // The engine power in effect at last_group_utime (the next interval drives with it) and
    // the scale the robot drove with, so that a reload predicts as the old code would have.
    std::optional<std::pair<int64_t, CommandedPower>> power_in_effect;
    double power_scale = 1.0;
    int64_t late_samples_used = 0;
    int64_t late_samples_dropped = 0;
    std::optional<ArrivalClaim> arrival;             // of the last waypoint reached
};

std::string to_json(const SavedState& state);
// Throws std::runtime_error saying what is wrong with the text.
SavedState saved_state_from_json(const std::string& text);

}  // namespace diddy::pathfinder
