#pragma once
// A range sensor's ray against the other robots of the world: each is its footprint's
// rectangle at its pose, and a ray that enters one reflects off the face it entered through, as
// it would off a wall's cell (grid_ray.hpp): the distance to that face and the cosine of its
// angle to the face's normal, which the range model's grazing limit judges.

#include "grid_ray.hpp"

#include "footprint.hpp"       // diddy::map's
#include "occupancy_grid.hpp"

#include <optional>
#include <vector>

namespace diddy::simulator {

// The other robots a robot's sensors may see: where each stands, all of one footprint.
struct RobotBodies {
    map::Footprint footprint;
    std::vector<map::Pose> poses;
};

// The first of `bodies` the ray meets within max_distance_m (its cell: the grid's cell where it
// meets it, so that two modules' echoes off one robot are known as one surface). A ray that
// starts inside a body passes out of it unseen: a robot does not see itself.
std::optional<map::RayHit> cast_ray_at_bodies(const map::OccupancyGrid& grid, const map::Footprint& footprint,
                                         const std::vector<map::Pose>& bodies, map::WorldPoint origin,
                                         double direction_rad, double max_distance_m);

}  // namespace diddy::simulator
