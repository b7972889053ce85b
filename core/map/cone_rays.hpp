#pragma once
// An ultrasonic module's cone as a fan of rays on a map: the simulator casts them to make the
// module's echo (components/simulator/range_model.hpp), and the pathfinder to know what the
// module should read where the estimate says the robot is. One fan for both, so that the
// pathfinder expects what the simulator's world gives.

#include <vector>

namespace diddy::map {

// As many rays as make neighbouring rays at most one cell apart at `max_range_m`, the cone's
// edges included: two rays closer than a cell's side cannot both pass a cell between them, so
// every cell the cone covers within range meets a ray. At least 2, at most 4096 (a map of
// millimetre cells).
int rays_across_cone(double cone_deg, double max_range_m, double cell_size_m);

// The rays' directions (radians, counter-clockwise from east), from one edge of the cone around
// `axis_rad` to the other.
std::vector<double> cone_ray_directions(double axis_rad, double cone_deg, int rays);

}  // namespace diddy::map
