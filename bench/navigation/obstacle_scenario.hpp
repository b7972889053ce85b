#pragma once
// One run of the obstacle benchmark, drawn from a seed: a start pose and a goal in free space
// on a map, with a route between them, and optionally one box the robot's map does not have,
// placed across that route (diddy-nav-bench --obstacles, bench/README.md).
//
//   const planning::Costmap costmap(map::load_map("maps/room.yaml"), map::Footprint{0.24, 0.20});
//   std::mt19937_64 random(seed);
//   const auto scenario = sample_scenario(costmap, random, /*with_box=*/true);

#include "costmap.hpp"
#include "obstacles.hpp"  // diddy::map's

#include <optional>
#include <random>

namespace diddy::navigation {

struct ScenarioSettings {
    double min_distance_m = 1.0;     // between the start and the goal, straight
    double box_side_m = 0.3;         // the unknown box's side
    double box_clearance_m = 1.0;    // from the box's centre to the start and to the goal, at least
    int attempts = 2000;             // draws before giving up (a map with no room for it)
};

struct Scenario {
    map::WorldPoint start;
    double start_bearing_deg = 0.0;  // compass degrees, the simulator's and the pathfinder's
    map::WorldPoint goal;
    std::optional<map::Box> box;     // in the world only, not on the robot's map
    double planned_m = 0.0;          // the route plan_route() finds on the robot's map
    // The shortest 8-connected grid route (shortest_route.hpp) in the world the robot meets:
    // the map with the box painted in. The yardstick for the route the robot took.
    double shortest_grid_m = 0.0;
    double shortest_any_angle_m = 0.0;  // that route string-pulled: near the shortest of all
};

// A scenario whose start and goal cells are not lethal on `costmap` (nor, with a box, on the
// world's), whose start pose puts the footprint on no wall at its bearing, with a planned route
// on the map, and with a box: the box crosses that route, its centre at least box_clearance_m
// from the start and the goal, and a route round it exists. nullopt after `attempts` draws.
std::optional<Scenario> sample_scenario(const planning::Costmap& costmap, std::mt19937_64& random, bool with_box,
                                        const ScenarioSettings& settings = {});

// The world the simulator's robot meets in a scenario: the map with its box painted in.
map::OccupancyGrid world_of(const map::OccupancyGrid& grid, const Scenario& scenario);

// Whether the footprint at `at` touches no wall at any bearing: a start the robot can turn in
// place at, as it does before it sets off.
bool can_turn_in_place(const map::OccupancyGrid& grid, const map::Footprint& footprint, map::WorldPoint at);

}  // namespace diddy::navigation
