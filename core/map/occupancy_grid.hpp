#pragma once
// A map as cells: one occupancy value per pixel of the map's image, in the ROS convention
// (nav_msgs/OccupancyGrid): 0 free ... 100 occupied, -1 unknown. Cells are kept as the image
// holds them, row 0 at the top (the largest y), so that a cell's (column, row) is the pixel a
// user finds in an image editor; the world frame is the simulator's (x east, y north, metres).

#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

namespace diddy::map {

// A pixel of the map's image: column from the left, row from the top.
struct Cell {
    int column = 0;
    int row = 0;
    friend bool operator==(const Cell&, const Cell&) = default;
};

struct WorldPoint {
    double x = 0.0;
    double y = 0.0;
};

// What a place in the world is. `outside` is beyond the map's edge: nothing is known there,
// and a caller decides what that means (the simulator: a wall).
enum class Occupancy { free, occupied, unknown, outside };

constexpr std::int8_t kFreeValue = 0;
constexpr std::int8_t kOccupiedValue = 100;
constexpr std::int8_t kUnknownValue = -1;

class OccupancyGrid {
public:
    // `values` row after row from the top row, width * height of them, each -1 or 0..100.
    // `origin` is the world position of the bottom-left corner of the bottom-left cell.
    // `source` names the file the grid came from, for messages ("" for a grid made in code).
    OccupancyGrid(int width, int height, double resolution, WorldPoint origin, std::vector<std::int8_t> values,
                  std::filesystem::path source = {});

    int width() const { return width_; }
    int height() const { return height_; }
    double resolution() const { return resolution_; }  // metres per cell
    WorldPoint origin() const { return origin_; }
    // The top-right corner of the top-right cell: with origin(), the map's extent in the world.
    WorldPoint far_corner() const { return {origin_.x + width_ * resolution_, origin_.y + height_ * resolution_}; }
    const std::filesystem::path& source() const { return source_; }

    // contains, center_of, value and occupancy are here, inline: every ray and every range
    // cone asks them for each cell it crosses.
    bool contains(Cell cell) const { return cell.column >= 0 && cell.column < width_ && cell.row >= 0 && cell.row < height_; }
    // The cell holding a world point, or nullopt beyond the edge. A point on the border
    // between two cells belongs to the one above it or to its right.
    std::optional<Cell> cell_at(WorldPoint point) const;
    // The cell a point would fall in if the grid went on forever (possibly outside it).
    Cell unbounded_cell_at(WorldPoint point) const;
    WorldPoint center_of(Cell cell) const {
        return {origin_.x + (cell.column + 0.5) * resolution_, origin_.y + (height_ - cell.row - 0.5) * resolution_};
    }

    // The value of a cell inside the grid (-1, 0..100).
    std::int8_t value(Cell cell) const {
        return values_[static_cast<std::size_t>(cell.row) * static_cast<std::size_t>(width_) +
                       static_cast<std::size_t>(cell.column)];
    }
    // Occupied from kOccupiedValue (Nav2's static layer's default lethal threshold), unknown
    // at -1, free below; `outside` for a cell beyond the edge.
    Occupancy occupancy(Cell cell) const {
        if (!contains(cell)) return Occupancy::outside;
        const std::int8_t v = value(cell);
        if (v < 0) return Occupancy::unknown;
        return v >= kOccupiedValue ? Occupancy::occupied : Occupancy::free;
    }
    Occupancy occupancy_at(WorldPoint point) const;

private:
    int width_;
    int height_;
    double resolution_;
    WorldPoint origin_;
    std::vector<std::int8_t> values_;
    std::filesystem::path source_;
};

}  // namespace diddy::map
