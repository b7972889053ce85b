#pragma once
// diddy-ctl's route commands: goto, goto --append and cancel. Each waits for the
// pathfinders' answers and says what they did; goto --wait then waits for the arrival.

#include "bus.hpp"

#include <chrono>

namespace diddy::ctl {

struct RouteRequest {
    double x = 0.0;
    double y = 0.0;
    bool append = false;
    bool cancel = false;
    bool answer = true;   // wait for the pathfinders' answers (--no-wait: fire and forget)
    bool arrival = false; // goto --wait: and for the robot to arrive
    std::chrono::milliseconds answer_timeout{3000};               // --timeout
    std::chrono::milliseconds within{std::chrono::minutes(10)};   // --within, for --wait
    bool json = false;
};

// Exit codes as in main.cpp: 0 done (arrived), 1 refused (or the route ended elsewhere),
// 2 bad usage, 3 no pathfinder answered, or the robot did not arrive in time.
int run_route_command(runtime::Bus& bus, const RouteRequest& request);

}  // namespace diddy::ctl
