#pragma once
// A lane graph's file (maps/*.lanes.toml; docs/traffic.md has the format): read, built, and
// checked against the map it is drawn on.

#include "lane_graph.hpp"

#include <filesystem>
#include <string>

namespace diddy::traffic {

struct LoadedLanes {
    LaneGraph graph;
    int deadlock_free_up_to = 0;  // fewest_stops_on_a_cycle() - 1: this many robots cannot deadlock
    std::string map;              // the map's file, as the lanes file names it, resolved beside it
};

// Reads the TOML drawing; throws LaneError with the file, the key and the fix (a file that does not
// exist: its path, the working directory a relative one was looked for in, and the fix).
LaneDrawing read_lane_drawing(const std::filesystem::path& file);

// Reads, builds and checks: the graph must be strongly connected, and with a map every lane must
// keep the robot's centre off the map's lethal cells (its footprint, the costmap's lethal radius).
// Throws LaneError naming the node or the point, and the fix.
LoadedLanes load_lanes(const std::filesystem::path& file);

}  // namespace diddy::traffic
