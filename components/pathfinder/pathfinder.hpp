#pragma once
// The pathfinder without the bus (the thesis's Finder block): measurements in, physical
// states out, commands edit the route. pathfinder_component.cpp only moves messages.
//
//   Reading -> check_measurement -> MeasurementGrouper -> Estimator -> Navigator -> PhysicalState
//   RouteCommand -> Route                                                ^ reads and pops the route

#include "estimator.hpp"
#include "measurement.hpp"
#include "measurement_grouper.hpp"
#include "movement_state.hpp"
#include "navigator.hpp"
#include "route.hpp"
#include "saved_state.hpp"
#include "stale_watch.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace diddy::pathfinder {

struct PathfinderSettings {
    EstimatorSettings estimator;
    NavigationSettings navigation;
    MeasurementLimits limits;
    Arena arena;
    std::size_t max_route_waypoints = 1000;
    bool group_by_utime = true;
    int64_t stale_after_us = 500'000;
};

// What DIDDY_PHYSICAL_STATE carries.
struct PhysicalState {
    int64_t utime = 0;  // the newest sample it was computed from (or the clock, when stopped as stale)
    Estimate estimate;
    MovementState movement_state = MovementState::stopped;
    std::optional<Waypoint> destination;
};

struct ProcessedGroup {
    PhysicalState state;
    NavigationDecision decision;
};

struct MeasurementOutcome {
    std::string rejection;                 // set when the measurement was refused
    std::vector<ProcessedGroup> processed;  // oldest first; often none (waiting for the other half)
    bool sensors_back = false;             // this measurement ended a stale period
};

class Pathfinder {
public:
    explicit Pathfinder(const PathfinderSettings& settings);

    // now_utime: the clock now, for the stale check only; the estimate uses sample time.
    MeasurementOutcome on_measurement(const Reading& reading, int64_t now_utime);
    CommandOutcome on_command(const RouteCommand& command);

    // The periodic stale-sensor check.
    StaleWatch::Change check_sensors(int64_t now_utime) { return stale_watch_.check(now_utime); }
    bool sensors_stale() const { return stale_watch_.stale(); }
    int64_t silence_us(int64_t now_utime) const { return stale_watch_.silence_us(now_utime); }
    // The estimate, told to stop (published while the sensors are silent).
    PhysicalState stopped_state(int64_t utime) const;

    const Estimate& estimate() const { return estimator_.estimate(); }
    const Route& route() const { return route_; }
    int64_t rejected_measurements() const { return rejected_measurements_; }

    SavedState save() const;
    // Continues from a saved state; returns a warning for every waypoint the arena now refuses.
    std::vector<std::string> restore(const SavedState& saved);

private:
    ProcessedGroup process(const SensorGroup& group);

    PathfinderSettings settings_;
    Estimator estimator_;
    MeasurementGrouper grouper_;
    Navigator navigator_;
    Route route_;
    StaleWatch stale_watch_;
    int64_t rejected_measurements_ = 0;
    MovementState last_movement_state_ = MovementState::stopped;  // what the navigator decided last
};

}  // namespace diddy::pathfinder
