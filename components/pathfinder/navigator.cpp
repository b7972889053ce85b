#include "navigator.hpp"

#include "angles.hpp"
#include "text.hpp"

#include <cmath>
#include <numbers>

namespace diddy::pathfinder {

bool Navigator::at(const Estimate& estimate, const Waypoint& waypoint) const {
    if (waypoint.via && !waypoint.corner) {
        // A planner's corner or a point on a long leg: the robot need not stop there, only pass
        // near it on its way, within via_radius_m, or have passed it (no longer ahead) within
        // twice that; a robot that turned back for a point it passed 6 cm beside would crawl.
        const double distance = std::hypot(estimate.x - waypoint.x, estimate.y - waypoint.y);
        if (distance <= settings_.via_radius_m) return true;
        const double bearing = estimate.bearing_deg * std::numbers::pi / 180.0;
        const bool ahead = (waypoint.x - estimate.x) * std::sin(bearing) + (waypoint.y - estimate.y) * std::cos(bearing) > 0.0;
        return !ahead && moving(estimate) && distance <= 2.0 * settings_.via_radius_m;
    }
    if (settings_.aim_radius_m <= 0.0) {  // the thesis's: inside the margin, per axis
        return std::abs(estimate.x - waypoint.x) <= settings_.destination_margin_m &&
               std::abs(estimate.y - waypoint.y) <= settings_.destination_margin_m;
    }
    double x = estimate.x;
    double y = estimate.y;
    if (moving(estimate)) {
        const double bearing = estimate.bearing_deg * std::numbers::pi / 180.0;
        // Signed: a robot backing off stops behind where it is.
        const double braking_m =
            settings_.stop_braking_mps2 > 0.0
                ? estimate.velocity_mps * std::abs(estimate.velocity_mps) / (2.0 * settings_.stop_braking_mps2)
                : 0.0;
        x += braking_m * std::sin(bearing);
        y += braking_m * std::cos(bearing);
        // Still ahead: the stop would come closer yet.
        if ((waypoint.x - x) * std::sin(bearing) + (waypoint.y - y) * std::cos(bearing) > 0.0) return false;
    }
    return std::hypot(x - waypoint.x, y - waypoint.y) <= settings_.aim_radius_m;
}

bool Navigator::passes_close(const Estimate& estimate, const Waypoint& waypoint, MovementState previous) const {
    if (!waypoint.via || waypoint.corner || settings_.aim_radius_m <= 0.0) return false;
    if (previous != MovementState::forward || estimate.velocity_mps <= settings_.moving_threshold_mps) return false;
    const double bearing = radians(estimate.bearing_deg);
    const double dx = waypoint.x - estimate.x, dy = waypoint.y - estimate.y;
    const double ahead_m = dx * std::sin(bearing) + dy * std::cos(bearing);
    const double beside_m = std::abs(dx * std::cos(bearing) - dy * std::sin(bearing));
    return ahead_m > 0.0 && beside_m <= settings_.aim_radius_m;
}

bool Navigator::certain(const Estimate& estimate) const {
    if (!estimate.uncertainty) return true;  // dead reckoning claims what it computes, as the thesis did
    const double limit = settings_.destination_margin_m / settings_.arrival_sigmas;
    return std::sqrt(estimate.uncertainty->xx_m2) <= limit && std::sqrt(estimate.uncertainty->yy_m2) <= limit;
}

std::string Navigator::why_uncertain(const Estimate& estimate) const {
    if (certain(estimate)) return "";
    return "stopped where it believes the waypoint is, but cannot know it arrived: the position's standard "
           "deviation is " +
           number_text(std::sqrt(estimate.uncertainty->xx_m2)) + " m in x and " +
           number_text(std::sqrt(estimate.uncertainty->yy_m2)) + " m in y (arrival_sigmas " +
           number_text(settings_.arrival_sigmas) + " of it must fit in destination_margin_m " +
           number_text(settings_.destination_margin_m) +
           "); check where it stands, calibrate (diddy-ctl calibrate speed) or widen the margin";
}

bool Navigator::moving(const Estimate& estimate) const {
    return std::abs(estimate.velocity_mps) > settings_.moving_threshold_mps;  // either way: REVERSE too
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
        // A planner's corner claims no arrival, so it cannot be an uncertain one.
        if (!destination->via) decision.uncertain = decision.uncertain || !certain(estimate);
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
    if (std::abs(error) <= on_course_within || passes_close(estimate, *destination, previous)) {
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
