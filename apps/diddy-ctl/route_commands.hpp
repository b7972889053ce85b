#pragma once
// diddy-ctl's route commands: goto, goto --append and cancel. Each waits for the
// pathfinders' answers and says what they did; goto says when no robot component is ACTIVE
// to drive the motors; goto --wait then waits for the pathfinder's claim that it arrived, and
// says at once when the pathfinder or the robot component stops or its host goes away.

#include "bus.hpp"
#include "host_client.hpp"

#include <chrono>
#include <functional>
#include <optional>
#include <string>

namespace diddy::ctl {

struct RouteRequest {
    double x = 0.0;
    double y = 0.0;
    bool append = false;
    bool cancel = false;
    std::string robot;    // --robot: whose channels; "" for the robot with no name
    bool answer = true;   // wait for the pathfinders' answers (--no-wait: fire and forget)
    bool arrival = false; // goto --wait: and for the robot to arrive
    std::chrono::milliseconds answer_timeout{3000};               // --timeout
    std::chrono::milliseconds within{std::chrono::minutes(10)};   // --within, for --wait
    // For --wait, robot time from the route's first state (a batch run's within_robot_s):
    // with sim time the same step ends a run that never arrives, however fast the machine.
    std::optional<std::chrono::microseconds> within_robot;
    // After the first answer, how long the others (several pathfinders on the bus) may take.
    // In one process (a batch run) every answer comes within microseconds of the first.
    std::chrono::milliseconds gather{100};
    bool json = false;
    // false: print nothing when every pathfinder took the command (a batch run's waypoints
    // before its last, so that --json prints one report); a refusal is printed as ever.
    bool print_when_taken = true;
    // Called once every pathfinder that answered took the route, before the wait for the
    // arrival (a batch run starts its simulator there); the report's wall time then counts from
    // its return. Returns "" or why the route cannot go on.
    std::function<std::string()> once_taken;
};

// Exit codes (exit_codes.hpp): 0 done (arrived: the pathfinder says so for this goal), 1
// refused (or the route ended without reaching it), 2 bad usage, 3 no pathfinder answered,
// or the robot did not arrive in time, 4 the pathfinder cannot know it arrived, 5 the
// pathfinder went away, 6 nothing drives the motors, 7 the true robot is not there.
int run_route_command(runtime::Bus& bus, host_client::HostClient& client, const RouteRequest& request);

}  // namespace diddy::ctl
