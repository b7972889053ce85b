#pragma once
// The global route on the costmap: A* over its cells (grid_search.hpp), then string pulling
// (any_angle.hpp) to a few straight legs, or a refusal that says why and what to do.
//
//   const PlanResult result = plan_route(costmap, robot_position, goal);
//   if (!result.route) reply_refused(result.refusal->message);     // nothing moves
//   else follow(result.route->waypoints);                          // waypoints[0] is the start
//   ...
//   if (costmap.apply_range(reading) && route_blocked(remaining_route, costmap)) replan();
//
// The route's waypoints are world points (x east, y north, metres): the start itself, corners
// at cell centres, the goal itself. Every leg keeps the robot's centre off lethal cells, so
// that (as far as the inscribed disc tells) the footprint touches no obstacle the costmap
// knows; the costmap's inflation makes legs along a wall dearer, so routes keep to the middle
// of an aisle. A plan of the shipped 200 x 200 maps takes a few milliseconds
// (bench/README.md, diddy-plan-bench).

#include "costmap.hpp"
#include "plan_refusal.hpp"

#include <cstdint>
#include <optional>
#include <vector>

namespace diddy::planning {

struct PlannerSettings {
    // How much a cell's cost lengthens a move into it: the move's length times
    // (1 + cost_weight x cost / 252). 0: the shortest route, hugging walls; larger: routes
    // further from obstacles, longer.
    double cost_weight = 2.0;
    // The costliest cell a shortcut of the string pulling may cross, unless the grid route
    // itself crossed a costlier one there. At the default costmap settings 128 is about
    // 0.23 m from an obstacle cell's centre.
    std::uint8_t shortcut_cost_limit = 128;
};

struct Route {
    std::vector<map::WorldPoint> waypoints;  // from the start to the goal, both included
    double length_m = 0.0;
};

struct PlanResult {
    std::optional<Route> route;      // set when planned
    std::optional<Refusal> refusal;  // set when refused
};

// The goal is checked before the start: it is the user's to change.
PlanResult plan_route(const Costmap& costmap, map::WorldPoint start, map::WorldPoint goal,
                      const PlannerSettings& settings = {});

// The first leg of `route` (its waypoints) that now crosses a lethal cell, for a caller that
// replans then. A leg whose start is lethal counts as blocked too: give the route from the
// robot's position onwards.
struct BlockedLeg {
    std::size_t leg;       // from waypoints[leg] to waypoints[leg + 1]
    map::Cell cell;        // the first lethal cell it crosses
    map::WorldPoint where; // that cell's centre
};
std::optional<BlockedLeg> route_blocked(const std::vector<map::WorldPoint>& route, const Costmap& costmap);

}  // namespace diddy::planning
