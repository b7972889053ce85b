#pragma once
// Routes on a lane graph, and what a graph guarantees: whether every node reaches every other,
// and how many robots it holds before a wait-for cycle becomes possible (docs/traffic.md).

#include "lane_graph.hpp"

#include <functional>
#include <optional>
#include <vector>

namespace diddy::traffic {

struct LaneRoute {
    std::vector<int> nodes;  // from the start to the goal, both included
    double length_m = 0.0;
};

// The shortest route along the lanes from `from` to `to` that enters no node `closed` says is
// closed (`from` itself may be); nullopt when there is none.
std::optional<LaneRoute> shortest_route(const LaneGraph& graph, int from, int to,
                                        const std::function<bool(int)>& closed = {});

// The nodes that cannot reach, or cannot be reached from, node 0: none when the graph is strongly
// connected, as a fleet's must be (a robot sent into a dead end could never leave it).
std::vector<int> not_strongly_connected(const LaneGraph& graph);

// The fewest nodes a robot may stop at (not boxes) on any directed cycle of the graph. A robot
// waits only for the stop node ahead of it on its own route, so robots can wait for each other in
// a ring only when they fill every stop node of a cycle: fewer robots than this cannot deadlock.
// 0 when no cycle has a stop node.
int fewest_stops_on_a_cycle(const LaneGraph& graph);

}  // namespace diddy::traffic
