#include "cone_rays.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace diddy::map {

int rays_across_cone(double cone_deg, double max_range_m, double cell_size_m) {
    // The arc between the cone's edges at the maximum range, in cells; one gap more than whole
    // cells fit in it keeps every gap below a cell.
    const double arc_cells = cone_deg * std::numbers::pi / 180.0 * max_range_m / cell_size_m;
    const double gaps = std::floor(arc_cells) + 1.0;
    return static_cast<int>(std::clamp(gaps + 1.0, 2.0, 4096.0));
}

std::vector<double> cone_ray_directions(double axis_rad, double cone_deg, int rays) {
    const double half_cone = cone_deg * std::numbers::pi / 180.0 / 2.0;
    const int count = std::max(rays, 2);
    const double between_rays = 2.0 * half_cone / (count - 1);
    std::vector<double> directions;
    directions.reserve(static_cast<std::size_t>(count));
    for (int i = 0; i < count; ++i) directions.push_back(axis_rad - half_cone + i * between_rays);
    return directions;
}

}  // namespace diddy::map
