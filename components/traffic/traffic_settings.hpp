#pragma once
// The traffic component's settings ([traffic] in docs/configuration.md).

#include <cstdint>
#include <string>
#include <vector>

namespace diddy::traffic {

struct TrafficSettings {
    std::string lanes;                  // the lane graph's file (maps/warehouse.lanes.toml); "": it idles
    std::vector<std::string> robots;    // the fleet: each robot's name (none with no lanes)
    double lookahead_m = 1.2;           // how far ahead of a robot its stop line is kept, while the way is free
    double reach_m = 0.15;              // a node is passed when the robot's centre comes this near it
    double release_m = 0.30;            // a node stays held while the robot's centre is this near it
    double join_m = 0.30;               // a robot farther than this from every node is off the lanes
    bool sooner_first = true;           // space goes first to the driving robot that would reach it sooner
    int64_t silent_after_us = 1'000'000;  // no state for this long: the robot has failed, an obstacle
    int64_t stuck_after_us = 30'000'000;  // driving, its way granted, and no progress this long: stuck, an obstacle (0: never)
    int64_t yield_after_us = 2'000'000;   // an idle robot in another's way this long is sent to park
    int64_t recover_us = 1'000'000;       // after a start without saved state: nothing granted this long
    int64_t tick_us = 100'000;            // how often grants are worked out
};

}  // namespace diddy::traffic
