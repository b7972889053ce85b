#pragma once
// diddy-ctl move and diddy-ctl traffic: the fleet's traffic component (docs/traffic.md). move
// asks it to send a robot to a place of the lane graph (or the node nearest X Y), prints its
// answer, and with --wait waits for the robot's pathfinder to say it arrived; --cancel stops
// the robot's move. traffic prints every robot as the component sees it.

#include "bus.hpp"

#include <chrono>
#include <optional>
#include <string>

namespace diddy::ctl {

struct MoveRequest {
    std::string robot;                    // --robot: required
    std::string place;                    // a place or node name, or "" with x, y
    std::optional<std::pair<double, double>> point;
    bool cancel = false;
    bool wait = false;                    // --wait: until the pathfinder claims the arrival
    std::chrono::milliseconds timeout{3000};
    std::chrono::milliseconds within{std::chrono::minutes(10)};
    bool json = false;
};

// 0 done (moved, or arrived with --wait), 1 refused (the reason printed), 2 no --robot, 3 no
// traffic component answered, or the robot did not arrive within --within, 4 it stopped
// there but its pathfinder cannot know it arrived.
int run_move_command(runtime::Bus& bus, const MoveRequest& request);

// 0 printed, 3 no traffic component reported within the timeout (it reports once a second).
int show_traffic(runtime::Bus& bus, std::chrono::milliseconds timeout, bool json);

}  // namespace diddy::ctl
