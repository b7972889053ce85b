#include "navigator.hpp"

#include "angles.hpp"

#include <cmath>

namespace diddy::pathfinder {

bool Navigator::at(const Estimate& estimate, const Waypoint& waypoint) const {
    return std::abs(estimate.x - waypoint.x) <= settings_.destination_margin_m &&
           std::abs(estimate.y - waypoint.y) <= settings_.destination_margin_m;
}

bool Navigator::moving(const Estimate& estimate) const {
    return estimate.velocity_mps > settings_.moving_threshold_mps;
}

NavigationDecision Navigator::decide(const Estimate& estimate, Route& route, MovementState previous) const {
    NavigationDecision decision;
    if (!route.destination()) {
        decision.movement_state = moving(estimate) ? MovementState::breaking : MovementState::stopped;
        return decision;
    }
    while (auto destination = route.destination()) {
        if (!at(estimate, *destination)) {
            break;
        }
        decision.reached.push_back(*destination);
        route.pop_destination();
    }
    const std::optional<Waypoint> destination = route.destination();
    if (!destination) {
        // The last waypoint is reached: power (0, 0) brakes the robot.
        decision.movement_state = MovementState::stopped;
        return decision;
    }

    const double optimal = bearing_towards_deg(estimate.x, estimate.y, destination->x, destination->y);
    const double error = wrap_turn_deg(optimal - estimate.bearing_deg);
    decision.optimal_bearing_deg = optimal;
    decision.bearing_error_deg = error;
    const bool rotating = previous == MovementState::rotate_left || previous == MovementState::rotate_right;
    const double on_course_within = rotating ? settings_.aim_margin_deg : settings_.bearing_margin_deg;
    if (std::abs(error) <= on_course_within) {
        decision.movement_state = MovementState::forward;
    } else if (moving(estimate)) {
        decision.movement_state = MovementState::breaking;
    } else {
        // Turning left lowers the compass bearing, so a negative error turns left.
        decision.movement_state = error < 0.0 ? MovementState::rotate_left : MovementState::rotate_right;
    }
    return decision;
}

}  // namespace diddy::pathfinder
