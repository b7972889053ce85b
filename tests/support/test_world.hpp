#pragma once
// Maps made in code for tests of rays and range sensors: a free map of 0.05 m cells, origin
// (0, 0), with walls where a test puts them.

#include "occupancy_grid.hpp"  // diddy::map's

#include <cmath>
#include <cstdint>
#include <vector>

namespace diddy::test {

class TestWorld {
public:
    static constexpr double cell = 0.05;

    TestWorld(double width_m, double height_m)
        : width_(static_cast<int>(std::lround(width_m / cell))), height_(static_cast<int>(std::lround(height_m / cell))),
          values_(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_), map::kFreeValue) {}

    // Every cell whose centre lies in [x0, x1] x [y0, y1] becomes occupied.
    TestWorld& wall(double x0, double y0, double x1, double y1) {
        for (int row = 0; row < height_; ++row) {
            for (int column = 0; column < width_; ++column) {
                const double x = (column + 0.5) * cell;
                const double y = (height_ - row - 0.5) * cell;
                if (x >= x0 && x <= x1 && y >= y0 && y <= y1) {
                    values_[static_cast<std::size_t>(row) * static_cast<std::size_t>(width_) +
                            static_cast<std::size_t>(column)] = map::kOccupiedValue;
                }
            }
        }
        return *this;
    }

    map::OccupancyGrid grid() const { return map::OccupancyGrid(width_, height_, cell, {0.0, 0.0}, values_); }

private:
    int width_;
    int height_;
    std::vector<std::int8_t> values_;
};

}  // namespace diddy::test
