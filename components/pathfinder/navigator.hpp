#pragma once
// The control algorithm (the thesis's PathHandler, Figures 7.8-7.12): at the destination
// -> next waypoint or stop; on course -> forward; off course while moving -> brake;
// off course and still -> rotate the shorter way.
//
// With the fused estimator two things change at the destination (set by pathfinder_config.cpp):
// - the robot is at a waypoint when the point where it would stop is within aim_radius_m of
//   it (half the margin): the estimate moved on by the braking distance v^2 / (2 braking_mps2),
//   once the waypoint is no longer ahead (the stop would come no closer). The thesis declared
//   arrival where the robot entered the margin and braked on past it, and a robot that passes
//   beside the waypoint would stop at the margin's edge; this one drives again, from closer.
// - it does not claim an arrival it cannot know: when the position's standard deviation, times
//   arrival_sigmas, is larger than the margin in x or in y, the waypoint is still taken as
//   reached (the robot stops where it believes it is; driving on would not make it surer,
//   nothing on this robot measures its position) but the decision says it is uncertain, and
//   the pathfinder warns and says so in its status.
// - on its way past a point that is not a corner (Waypoint::via), a robot driving straight on
//   that will pass within aim_radius_m of the point keeps going, whatever its bearing error:
//   the error to a point grows as the robot nears it (3 cm beside it, over 5 degrees from
//   0.34 m away), and stopping to re-aim by a few degrees costs a DiddyBorg about 8 s (braking,
//   turning, and 0.08 m/s again). Beside the lane by at most that much, it re-aims at the next
//   corner or goal, where it stops anyway.

#include "estimate.hpp"
#include "movement_state.hpp"
#include "route.hpp"

#include <optional>
#include <string>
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
    double stop_braking_mps2 = 0.0;        // > 0: judge arrival where the robot would stop (fused)
    double aim_radius_m = 0.0;             // > 0: arrival within this distance of the stop point (fused)
    double arrival_sigmas = 2.0;           // an arrival is certain within this many standard deviations
    double via_radius_m = 0.15;            // a planner's corner (Waypoint::via) is passed within this
};

struct NavigationDecision {
    MovementState movement_state = MovementState::stopped;
    std::vector<Waypoint> reached;               // waypoints reached (and dropped) by this decision
    std::optional<double> optimal_bearing_deg;   // towards the destination, when there is one
    std::optional<double> bearing_error_deg;     // optimal - current in (-180, 180]
    bool uncertain = false;                      // a waypoint reached, but the position is too uncertain to know
};

class Navigator {
public:
    explicit Navigator(const NavigationSettings& settings) : settings_(settings) {}

    // Decides the next movement state from the estimate and the state decided last;
    // drops every waypoint the estimate has reached.
    NavigationDecision decide(const Estimate& estimate, Route& route,
                              MovementState previous = MovementState::stopped) const;

    bool at(const Estimate& estimate, const Waypoint& waypoint) const;
    // Whether the estimate is sure enough of its position to know an arrival.
    bool certain(const Estimate& estimate) const;
    // Why an arrival at this estimate cannot be known, with the fix ("" when it is certain).
    std::string why_uncertain(const Estimate& estimate) const;
    bool moving(const Estimate& estimate) const;

private:
    // Driving forward towards a point that is not a corner, it will pass within aim_radius_m.
    bool passes_close(const Estimate& estimate, const Waypoint& waypoint, MovementState previous) const;

    NavigationSettings settings_;
};

}  // namespace diddy::pathfinder
