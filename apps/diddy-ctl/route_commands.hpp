#pragma once
// diddy-ctl's route commands: goto, goto --append and cancel on DIDDY_COMMAND, and waiting
// for the robot to arrive by watching DIDDY_PHYSICAL_STATE (and DIDDY_GROUND_TRUTH, where a
// simulator publishes it).

#include "bus.hpp"

#include <chrono>

namespace diddy::ctl {

struct GotoRequest {
    double x = 0.0;
    double y = 0.0;
    bool append = false;
    bool wait = false;
    std::chrono::milliseconds within{std::chrono::minutes(10)};  // how long --wait waits
    bool json = false;
};

// Exit codes as in main.cpp: 0 arrived (or sent), 1 the pathfinder did not take it, 3 timed out.
int run_goto(host::Bus& bus, const GotoRequest& request);
int run_cancel(host::Bus& bus);

}  // namespace diddy::ctl
