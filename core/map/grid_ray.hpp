#pragma once
// A ray through a map's cells, to the first one that reflects: what a range sensor's pulse
// meets (the simulator's sensors, the pathfinder's expected ranges). Occupied cells reflect, and so does everything beyond the map's edge (the simulator's
// world ends in a wall there, as where_blocked treats it); free and unknown cells let it pass.
// The cells are visited in order along the ray (Amanatides and Woo's traversal), so the first
// reflecting one is the nearest, and the face it was entered through gives the surface's
// normal: a grid's walls are made of cell edges, each facing one of the four axes.

#include "occupancy_grid.hpp"

#include <optional>

namespace diddy::map {

struct RayHit {
    Cell cell;            // the reflecting cell (possibly beyond the map's edge)
    double distance_m = 0.0;   // from the ray's origin to the face it entered the cell through
    // The cosine of the angle between the ray and the face's normal: 1 head on, 0 grazing.
    // 1 when the ray starts inside the cell (no face was crossed).
    double cos_incidence = 1.0;
    // The face's unit normal, pointing back towards the ray's origin: what a range's change with
    // the origin's place and the ray's direction follows. (0, 0) when no face was crossed.
    WorldPoint normal;
};

// `direction_rad`: the ray's direction in the world, counter-clockwise from east (+x).
// Nothing reflecting within `max_distance_m`: nullopt.
std::optional<RayHit> cast_ray(const OccupancyGrid& grid, WorldPoint origin, double direction_rad,
                               double max_distance_m);

}  // namespace diddy::map
