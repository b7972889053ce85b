#include "plan_refusal.hpp"

#include <fmt/format.h>

#include <cmath>

namespace diddy::planning {
namespace {

std::string point_text(map::WorldPoint point) { return fmt::format("({:.2f}, {:.2f})", point.x, point.y); }

std::string extent_text(const map::OccupancyGrid& grid) {
    const map::WorldPoint low = grid.origin(), high = grid.far_corner();
    return fmt::format("{}, which spans x {:.2f} to {:.2f} and y {:.2f} to {:.2f}", map_file_text(grid), low.x, high.x,
                       low.y, high.y);
}

// "the robot's centre must stay more than 0.18 m from obstacles, to turn in place"
std::string clearance_text(const Costmap& costmap) {
    return fmt::format("the robot's centre must stay more than {:.2f} m from obstacles, to turn in place",
                       costmap.lethal_radius_m());
}

std::string metres(double value) { return fmt::format("{:.2f}", value); }

}  // namespace

double narrowest_gap_m(const Costmap& costmap) {
    const double resolution = costmap.grid().resolution();
    const int lethal_band = static_cast<int>(std::floor(costmap.lethal_radius_m() / resolution + 1e-9));
    return (2 * lethal_band + 1) * resolution;
}

std::optional<Refusal> start_refusal(const Costmap& costmap, map::WorldPoint start) {
    const map::OccupancyGrid& grid = costmap.grid();
    if (!grid.cell_at(start))
        return Refusal{RefusalReason::start_beyond_map, "the robot's position " + point_text(start) + " is beyond " +
                                                            extent_text(grid) +
                                                            ": check the map's origin and the robot's start pose"};
    if (!costmap.lethal_at(start)) return std::nullopt;
    const ObstacleNear near = *costmap.obstacle_near_at(start);
    if (near.distance_m == 0.0)
        return Refusal{RefusalReason::start_blocked, "the robot at " + point_text(start) + " stands in " +
                                                         describe(near, grid) +
                                                         ": no route leaves an obstacle; back the robot out of it "
                                                         "and ask again"};
    return Refusal{RefusalReason::start_blocked,
                   "the robot at " + point_text(start) + " is " + metres(near.distance_m) + " m from " +
                       describe(near, grid) + ", too close to plan from: " + clearance_text(costmap) +
                       "; back it away and ask again"};
}

std::optional<Refusal> goal_refusal(const Costmap& costmap, map::WorldPoint goal) {
    const map::OccupancyGrid& grid = costmap.grid();
    if (!grid.cell_at(goal))
        return Refusal{RefusalReason::goal_beyond_map,
                       "the goal " + point_text(goal) + " is beyond " + extent_text(grid) + ": choose a goal inside it"};
    if (!costmap.lethal_at(goal)) return std::nullopt;
    const ObstacleNear near = *costmap.obstacle_near_at(goal);
    if (near.distance_m == 0.0)
        return Refusal{RefusalReason::goal_in_obstacle,
                       "the goal " + point_text(goal) + " is inside " + describe(near, grid) +
                           ": choose a goal in free space"};
    return Refusal{RefusalReason::goal_too_close,
                   "the goal " + point_text(goal) + " is " + metres(near.distance_m) + " m from " +
                       describe(near, grid) + ", too close for the robot: " + clearance_text(costmap) +
                       "; choose a goal further from it"};
}

Refusal no_route_refusal(const Costmap& costmap, map::WorldPoint start, map::WorldPoint goal) {
    return Refusal{RefusalReason::no_route,
                   "no route from the robot at " + point_text(start) + " to the goal " + point_text(goal) +
                       ": walls or obstacles enclose the goal (or the robot), or every gap on the way is narrower "
                       "than the " +
                       metres(narrowest_gap_m(costmap)) + " m the robot needs; choose another goal or clear the way"};
}

}  // namespace diddy::planning
