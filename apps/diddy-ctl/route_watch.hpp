#pragma once
// Who drives a route, as their hosts' statuses show them: the pathfinders that took it, and
// the robot components that turn its physical states into engine power. goto checks that
// one is there to drive, goto --wait what a host's change means for the route.

#include "host_client.hpp"
#include "instance_lookup.hpp"

#include <chrono>
#include <string>
#include <vector>

namespace diddy::ctl {

struct RouteDrivers {
    std::vector<FoundInstance> pathfinders;  // that accepted the goal
    std::vector<FoundInstance> robots;       // ACTIVE when it was accepted
};

// Why nothing will move, with the fix ("" when a robot component of `robot` is ACTIVE). The
// robot component (robot.so) turns the pathfinder's physical state into engine power, with the
// simulator and with a motor driver (thunderborg, picoborg_rev) alike.
std::string why_not_driven(const host_client::BusDirectory& directory, const std::string& robot);

struct Verdict {
    int exit_code = 0;  // 0: the route goes on
    std::string why;    // else what happened, with the fix
};
// What a changed or silent host means for the route: nothing when its drivers are ACTIVE
// after all (a reload passes through other states). Asks the host itself (a list, for at
// most `timeout`): it answers after any reload in progress, so its answer is a state that
// stays. `what`: "destination (x, y)".
Verdict judge_host(host_client::HostClient& client, const std::string& host, const RouteDrivers& drivers,
                   std::chrono::milliseconds timeout, const std::string& what);

}  // namespace diddy::ctl
