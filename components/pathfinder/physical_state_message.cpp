#include "physical_state_message.hpp"

#include <diddy/command_t.hpp>

namespace diddy::pathfinder {

// The logic's numbers are the messages': the component and the limit loop cast between them.
static_assert(static_cast<int>(MovementState::stopped) == diddy::physical_state_t::STOPPED);
static_assert(static_cast<int>(MovementState::forward) == diddy::physical_state_t::FORWARD);
static_assert(static_cast<int>(MovementState::breaking) == diddy::physical_state_t::BREAKING);
static_assert(static_cast<int>(MovementState::rotate_left) == diddy::physical_state_t::ROTATE_LEFT);
static_assert(static_cast<int>(MovementState::rotate_right) == diddy::physical_state_t::ROTATE_RIGHT);
static_assert(static_cast<int>(MovementState::reverse) == diddy::physical_state_t::REVERSE);
static_assert(route_action::go_to == diddy::command_t::GOTO);
static_assert(route_action::append == diddy::command_t::APPEND);
static_assert(route_action::cancel == diddy::command_t::CANCEL);

diddy::physical_state_t physical_state_message(const PhysicalState& state, const Pathfinder& pathfinder) {
    diddy::physical_state_t message{};
    message.utime = state.utime;
    message.x = state.estimate.x;
    message.y = state.estimate.y;
    message.bearing_deg = state.estimate.bearing_deg;
    message.velocity = state.estimate.velocity_mps;
    message.acceleration = state.estimate.acceleration_mps2;
    message.movement_state = static_cast<int8_t>(state.movement_state);
    message.has_destination = state.destination.has_value();
    // 0 rather than NaN without a destination: JSON (the panel) has no NaN.
    message.dest_x = state.destination ? state.destination->x : 0.0;
    message.dest_y = state.destination ? state.destination->y : 0.0;
    message.has_uncertainty = state.estimate.uncertainty.has_value();
    if (const auto& uncertainty = state.estimate.uncertainty) {
        message.position_covariance[0] = uncertainty->xx_m2;
        message.position_covariance[1] = uncertainty->xy_m2;
        message.position_covariance[2] = uncertainty->yy_m2;
        message.bearing_sd_deg = uncertainty->bearing_sd_deg;
        message.velocity_sd_mps = uncertainty->velocity_sd_mps;
    }
    if (const auto& arrival = state.arrival) {
        message.arrival_request_id = arrival->request_id;
        message.arrival = arrival->known ? diddy::physical_state_t::ARRIVED : diddy::physical_state_t::ARRIVAL_UNKNOWN;
        message.arrival_problem = arrival->problem;
    }
    message.estimator = estimator_name(pathfinder.estimator_kind());
    message.late_samples_used = pathfinder.late_samples_used();
    message.late_samples_dropped = pathfinder.late_samples_dropped();
    return message;
}

}  // namespace diddy::pathfinder
