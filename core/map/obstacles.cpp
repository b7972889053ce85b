#include "obstacles.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace diddy::map {

namespace {

// A box's edge in cells from the origin. An edge given on a cell line (0.7 m on a 0.05 m grid)
// divides to 13.999999999999998: snapped back to the line, so the box does not take a cell it
// only touches.
double edge_in_cells(double metres_from_origin, double resolution) {
    const double cells = metres_from_origin / resolution;
    const double line = std::round(cells);
    return std::abs(cells - line) < 1e-6 ? line : cells;
}

}  // namespace

std::string describe(const Box& box) {
    return fmt::format("box ({:g}, {:g})-({:g}, {:g})", box.x_min, box.y_min, box.x_max, box.y_max);
}

std::optional<std::string> box_problem(const OccupancyGrid& grid, const Box& box) {
    for (double corner : {box.x_min, box.y_min, box.x_max, box.y_max}) {
        if (!std::isfinite(corner)) return describe(box) + " has a corner that is not a number";
    }
    if (!(box.x_min < box.x_max) || !(box.y_min < box.y_max)) {
        return describe(box) + " is empty: give the lower-left corner first, then the upper-right";
    }
    const WorldPoint origin = grid.origin(), end = grid.far_corner();
    if (box.x_min < origin.x || box.y_min < origin.y || box.x_max > end.x || box.y_max > end.y) {
        return fmt::format("{} reaches beyond the map, which spans x [{:g}, {:g}] y [{:g}, {:g}]", describe(box),
                           origin.x, end.x, origin.y, end.y);
    }
    return std::nullopt;
}

OccupancyGrid with_obstacles(const OccupancyGrid& grid, const std::vector<Box>& boxes) {
    std::vector<std::int8_t> values(static_cast<std::size_t>(grid.width()) * static_cast<std::size_t>(grid.height()));
    for (int row = 0; row < grid.height(); ++row) {
        for (int column = 0; column < grid.width(); ++column) {
            values[static_cast<std::size_t>(row) * grid.width() + column] = grid.value({column, row});
        }
    }
    const double resolution = grid.resolution();
    const WorldPoint origin = grid.origin();
    for (const Box& box : boxes) {
        // Columns and rows from the bottom whose squares overlap the box with a positive area.
        const auto first = [&](double edge, double from) {
            return std::max(0, static_cast<int>(std::floor(edge_in_cells(edge - from, resolution))));
        };
        const auto last = [&](double edge, double from, int cells) {
            return std::min(cells, static_cast<int>(std::ceil(edge_in_cells(edge - from, resolution))));
        };
        const int first_column = first(box.x_min, origin.x), last_column = last(box.x_max, origin.x, grid.width());
        const int first_up = first(box.y_min, origin.y), last_up = last(box.y_max, origin.y, grid.height());
        for (int up = first_up; up < last_up; ++up) {
            const int row = grid.height() - 1 - up;
            for (int column = first_column; column < last_column; ++column) {
                values[static_cast<std::size_t>(row) * grid.width() + column] = kOccupiedValue;
            }
        }
    }
    return OccupancyGrid(grid.width(), grid.height(), resolution, origin, std::move(values), grid.source());
}

}  // namespace diddy::map
