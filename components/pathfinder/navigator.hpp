#pragma once
// The control algorithm (the thesis's PathHandler, Figures 7.8-7.12): at the destination
// -> next waypoint or stop; on course -> forward; off course while moving -> brake;
// off course and still -> rotate the shorter way.

#include "estimator.hpp"
#include "movement_state.hpp"
#include "route.hpp"

#include <optional>
#include <vector>

namespace diddy::pathfinder {

struct NavigationSettings {
    double destination_margin_m = 0.10;  // in x and in y (thesis: 10 px)
    double bearing_margin_deg = 5.0;
    // Once rotating, keep rotating until this close to the optimal bearing. The thesis
    // stopped as soon as it was within bearing_margin_deg, so the robot left at the margin's
    // edge, drifted past it within a few centimetres, braked and turned again: a stop-go
    // crawl (about 203 s for the prototype run instead of about 45 s). Equal to
    // bearing_margin_deg gives the thesis's behaviour.
    double aim_margin_deg = 1.0;
    double moving_threshold_mps = 0.001;  // slower than this counts as standing still
};

struct NavigationDecision {
    MovementState movement_state = MovementState::stopped;
    std::vector<Waypoint> reached;               // waypoints reached (and dropped) by this decision
    std::optional<double> optimal_bearing_deg;   // towards the destination, when there is one
    std::optional<double> bearing_error_deg;     // optimal - current in (-180, 180]
};

class Navigator {
public:
    explicit Navigator(const NavigationSettings& settings) : settings_(settings) {}

    // Decides the next movement state from the estimate and the state decided last;
    // drops every waypoint the estimate has reached.
    NavigationDecision decide(const Estimate& estimate, Route& route,
                              MovementState previous = MovementState::stopped) const;

    bool at(const Estimate& estimate, const Waypoint& waypoint) const;
    bool moving(const Estimate& estimate) const;

private:
    NavigationSettings settings_;
};

}  // namespace diddy::pathfinder
