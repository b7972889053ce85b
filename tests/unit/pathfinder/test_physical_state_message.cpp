// A physical state as DIDDY_PHYSICAL_STATE carries it (physical_state_message.hpp): the
// estimate, the decision, the destination (0 without one: JSON has no NaN), the uncertainty,
// the arrival claim, and the pathfinder's estimator and late-sample counts.

#include "pathfinder.hpp"
#include "physical_state_message.hpp"

#include <catch2/catch.hpp>

using namespace diddy::pathfinder;
using diddy::physical_state_t;

TEST_CASE("physical state message: the state with its destination, uncertainty and arrival", "[message]") {
    const Pathfinder pathfinder{PathfinderSettings{}};
    PhysicalState state;
    state.utime = 4'200'000;
    state.estimate = {1.5, 2.5, 45.0, 0.2, -0.1, Uncertainty{0.01, 0.002, 0.03, 1.5, 0.05}};
    state.movement_state = MovementState::rotate_left;
    state.destination = Waypoint{2.5, 3.5};
    state.arrival = ArrivalClaim{7, false, "cannot know"};

    const physical_state_t message = physical_state_message(state, pathfinder);
    CHECK(message.utime == 4'200'000);
    CHECK((message.x == 1.5 && message.y == 2.5 && message.bearing_deg == 45.0));
    CHECK((message.velocity == 0.2 && message.acceleration == -0.1));
    CHECK(message.movement_state == int{physical_state_t::ROTATE_LEFT});
    CHECK((message.has_destination && message.dest_x == 2.5 && message.dest_y == 3.5));
    CHECK(message.has_uncertainty);
    CHECK((message.position_covariance[0] == 0.01 && message.position_covariance[1] == 0.002 &&
           message.position_covariance[2] == 0.03));
    CHECK((message.bearing_sd_deg == 1.5 && message.velocity_sd_mps == 0.05));
    CHECK(message.arrival_request_id == 7);
    CHECK(message.arrival == int{physical_state_t::ARRIVAL_UNKNOWN});
    CHECK(message.arrival_problem == "cannot know");
    CHECK(message.estimator == estimator_name(pathfinder.estimator_kind()));
    CHECK(message.late_samples_used == 0);
    CHECK(message.late_samples_dropped == 0);
}

TEST_CASE("physical state message: no destination is 0, 0 and no uncertainty is none", "[message]") {
    const Pathfinder pathfinder{PathfinderSettings{}};
    PhysicalState state;
    state.estimate = {1.0, 1.0, 90.0, 0.0, 0.0, std::nullopt};
    const physical_state_t message = physical_state_message(state, pathfinder);
    CHECK_FALSE(message.has_destination);
    CHECK((message.dest_x == 0.0 && message.dest_y == 0.0));
    CHECK_FALSE(message.has_uncertainty);
    CHECK(message.movement_state == int{physical_state_t::STOPPED});
    CHECK(message.arrival_request_id == 0);
}
