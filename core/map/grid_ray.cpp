#include "grid_ray.hpp"

#include <cmath>
#include <limits>

namespace diddy::map {
namespace {

bool reflects(const OccupancyGrid& grid, Cell cell) {
    const Occupancy occupancy = grid.occupancy(cell);
    return occupancy == Occupancy::occupied || occupancy == Occupancy::outside;
}

}  // namespace

std::optional<RayHit> cast_ray(const OccupancyGrid& grid, WorldPoint origin, double direction_rad,
                               double max_distance_m) {
    constexpr double never = std::numeric_limits<double>::infinity();
    // In cells: x counts columns from the left, y cells from the bottom (rows count from the top).
    const double resolution = grid.resolution();
    const double x = (origin.x - grid.origin().x) / resolution;
    const double y = (origin.y - grid.origin().y) / resolution;
    int column = static_cast<int>(std::floor(x));
    int from_bottom = static_cast<int>(std::floor(y));
    const auto cell = [&] { return Cell{column, grid.height() - 1 - from_bottom}; };
    if (reflects(grid, cell())) return RayHit{cell(), 0.0, 1.0, {}};

    const double dx = std::cos(direction_rad);
    const double dy = std::sin(direction_rad);
    const int step_x = dx > 0.0 ? 1 : -1;
    const int step_y = dy > 0.0 ? 1 : -1;
    // The ray's length (in cells) to the next vertical and horizontal cell edge, and between edges.
    double to_x_edge = dx > 0.0 ? (column + 1 - x) / dx : dx < 0.0 ? (column - x) / dx : never;
    double to_y_edge = dy > 0.0 ? (from_bottom + 1 - y) / dy : dy < 0.0 ? (from_bottom - y) / dy : never;
    const double x_edge_spacing = dx != 0.0 ? 1.0 / std::abs(dx) : never;
    const double y_edge_spacing = dy != 0.0 ? 1.0 / std::abs(dy) : never;
    const double longest = max_distance_m / resolution;
    // Every cell beyond the edge reflects, so the loop ends at the map's edge at the latest.
    for (;;) {
        double travelled = 0.0;
        double cos_incidence = 0.0;
        WorldPoint normal;
        if (to_x_edge < to_y_edge) {
            travelled = to_x_edge;
            to_x_edge += x_edge_spacing;
            column += step_x;
            cos_incidence = std::abs(dx);  // a vertical edge: its normal is along x
            normal = {-static_cast<double>(step_x), 0.0};
        } else {
            travelled = to_y_edge;
            to_y_edge += y_edge_spacing;
            from_bottom += step_y;
            cos_incidence = std::abs(dy);
            normal = {0.0, -static_cast<double>(step_y)};
        }
        if (travelled > longest) return std::nullopt;
        if (reflects(grid, cell())) return RayHit{cell(), travelled * resolution, cos_incidence, normal};
    }
}

}  // namespace diddy::map
