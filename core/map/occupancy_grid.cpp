#include "occupancy_grid.hpp"

#include "map_error.hpp"

#include <cmath>
#include <string>

namespace diddy::map {

OccupancyGrid::OccupancyGrid(int width, int height, double resolution, WorldPoint origin,
                             std::vector<std::int8_t> values, std::filesystem::path source)
    : width_(width), height_(height), resolution_(resolution), origin_(origin), values_(std::move(values)),
      source_(std::move(source)) {
    // Programming errors, not a user's: the loader has checked the file's values already.
    if (width_ <= 0 || height_ <= 0 || !(resolution_ > 0.0))
        throw MapError("an occupancy grid needs a positive size and resolution");
    if (values_.size() != static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_))
        throw MapError("an occupancy grid of " + std::to_string(width_) + " x " + std::to_string(height_) +
                       " cells was given " + std::to_string(values_.size()) + " values");
}

Cell OccupancyGrid::unbounded_cell_at(WorldPoint point) const {
    const int column = static_cast<int>(std::floor((point.x - origin_.x) / resolution_));
    const int from_bottom = static_cast<int>(std::floor((point.y - origin_.y) / resolution_));
    return {column, height_ - 1 - from_bottom};
}

std::optional<Cell> OccupancyGrid::cell_at(WorldPoint point) const {
    const Cell cell = unbounded_cell_at(point);
    if (!contains(cell)) return std::nullopt;
    return cell;
}

Occupancy OccupancyGrid::occupancy_at(WorldPoint point) const { return occupancy(unbounded_cell_at(point)); }

}  // namespace diddy::map
