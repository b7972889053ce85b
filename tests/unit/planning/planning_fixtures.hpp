#pragma once
// Grids for the planning tests drawn as text: '#' a wall, '?' unknown, anything else free; the
// first string is the top row. The origin is (0, 0), so cell (c, r) of an h-row grid at
// resolution s spans x from c*s and y from (h - r - 1)*s.

#include "costmap.hpp"
#include "occupancy_grid.hpp"

#include <string>
#include <vector>

namespace diddy::planning::test {

inline map::OccupancyGrid drawn_grid(const std::vector<std::string>& rows, double resolution = 0.05,
                                     const std::string& source = "test.pgm") {
    std::vector<std::int8_t> values;
    for (const std::string& row : rows)
        for (const char pixel : row)
            values.push_back(pixel == '#' ? map::kOccupiedValue : pixel == '?' ? map::kUnknownValue : map::kFreeValue);
    return map::OccupancyGrid(static_cast<int>(rows.at(0).size()), static_cast<int>(rows.size()), resolution, {0.0, 0.0},
                              std::move(values), source);
}

// An empty grid of `columns` x `rows` cells.
inline map::OccupancyGrid empty_grid(int columns, int rows, double resolution = 0.05) {
    return drawn_grid(std::vector<std::string>(static_cast<std::size_t>(rows), std::string(static_cast<std::size_t>(columns), '.')),
                      resolution);
}

// The DiddyBorg's footprint (components/simulator's default): inscribed radius 0.10 m,
// circumscribed 0.156 m (the default lethal radius is that and half a cell).
inline const map::Footprint kDiddyBorg{0.24, 0.20};

// Nav2's geometry: lethal within the inscribed radius (0.10 m), its decay, and every echo marked, even one
// beside a map wall. The tests of the inflation's and the marking's mechanics use it; the
// defaults have tests of their own.
inline CostmapSettings nav2_inscribed() {
    CostmapSettings settings;
    settings.lethal_radius_m = 0.10;
    settings.cost_scaling_per_m = 10.0;  // Nav2's default decay
    settings.map_echo_tolerance_m = 0.0;
    return settings;
}

}  // namespace diddy::planning::test
