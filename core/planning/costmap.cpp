#include "costmap.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace diddy::planning {
namespace {

// A distance this much beyond a radius still counts as within it: cell distances are
// multiples of the resolution, and 2 x 0.05 must be within 0.10.
constexpr double kWithin = 1e-9;

}  // namespace

double turning_radius_m(map::Footprint footprint, double resolution) {
    return footprint.turning_reach_m() + resolution / 2.0;
}

Costmap::Costmap(map::OccupancyGrid grid, map::Footprint footprint, CostmapSettings settings)
    : grid_(std::move(grid)), footprint_(footprint), settings_(settings),
      lethal_radius_m_(settings.lethal_radius_m > 0.0 ? settings.lethal_radius_m
                                                      : turning_radius_m(footprint, grid_.resolution())) {
    const std::size_t cells = static_cast<std::size_t>(grid_.width()) * static_cast<std::size_t>(grid_.height());
    obstacles_.assign(cells, kNone);
    costs_.assign(cells, kFreeCost);
    nearest_.assign(cells, -1);
    for (int row = 0; row < grid_.height(); ++row)
        for (int column = 0; column < grid_.width(); ++column) {
            const map::Occupancy occupancy = grid_.occupancy({column, row});
            if (occupancy == map::Occupancy::occupied ||
                (occupancy == map::Occupancy::unknown && !settings_.allow_unknown))
                obstacles_[index({column, row})] = kStatic;
        }

    // The inflation kernel: every offset within the larger radius, nearest first, so the first
    // obstacle a cell finds going down it is its nearest.
    const double resolution = grid_.resolution();
    const double radius = std::max(settings_.inflation_radius_m, lethal_radius_m_);
    kernel_reach_ = static_cast<int>(std::floor(radius / resolution + kWithin));
    for (int d_row = -kernel_reach_; d_row <= kernel_reach_; ++d_row)
        for (int d_column = -kernel_reach_; d_column <= kernel_reach_; ++d_column) {
            const double distance = resolution * std::hypot(d_column, d_row);
            if (distance > radius + kWithin) continue;
            std::uint8_t cost = kObstacleCost;
            if (distance > 0.0) cost = kInscribedCost;
            if (distance > lethal_radius_m_ + kWithin)
                cost = static_cast<std::uint8_t>((kInscribedCost - 1) *
                                                 std::exp(-settings_.cost_scaling_per_m * (distance - lethal_radius_m_)));
            kernel_.push_back({d_column, d_row, static_cast<std::ptrdiff_t>(d_row) * grid_.width() + d_column, distance, cost});
        }
    std::stable_sort(kernel_.begin(), kernel_.end(),
                     [](const KernelCell& a, const KernelCell& b) { return a.distance_m < b.distance_m; });
    inflate(0, 0, grid_.width() - 1, grid_.height() - 1);
}

std::size_t Costmap::index(map::Cell cell) const {
    return static_cast<std::size_t>(cell.row) * static_cast<std::size_t>(grid_.width()) +
           static_cast<std::size_t>(cell.column);
}

bool Costmap::is_obstacle(map::Cell cell) const {
    if (!grid_.contains(cell)) return true;
    return obstacles_[index(cell)] != kNone;
}

bool Costmap::is_sensed(map::Cell cell) const { return grid_.contains(cell) && obstacles_[index(cell)] == kSensed; }

std::uint8_t Costmap::cost(map::Cell cell) const {
    return grid_.contains(cell) ? costs_[index(cell)] : kObstacleCost;
}

std::uint8_t Costmap::cost_at(map::WorldPoint point) const { return cost(grid_.unbounded_cell_at(point)); }

void Costmap::inflate(int first_column, int first_row, int last_column, int last_row) {
    for (int row = std::max(first_row, 0); row <= std::min(last_row, grid_.height() - 1); ++row)
        for (int column = std::max(first_column, 0); column <= std::min(last_column, grid_.width() - 1); ++column)
            set_nearest(index({column, row}), nearest_obstacle({column, row}));
}

std::int32_t Costmap::nearest_obstacle(map::Cell cell, std::size_t first) const {
    const int width = grid_.width();
    const bool inside = cell.row >= kernel_reach_ && cell.row < grid_.height() - kernel_reach_ &&
                        cell.column >= kernel_reach_ && cell.column < width - kernel_reach_;
    const std::size_t here = index(cell);
    for (std::size_t k = first; k < kernel_.size(); ++k) {
        const KernelCell& near = kernel_[k];
        // A cell whose whole kernel lies inside the grid skips the edge test.
        const bool obstacle = inside ? obstacles_[here + near.offset] != kNone
                                     : is_obstacle({cell.column + near.d_column, cell.row + near.d_row});
        if (obstacle) return static_cast<std::int32_t>(k);
    }
    return -1;
}

void Costmap::set_nearest(std::size_t cell, std::int32_t nearest) {
    nearest_[cell] = nearest;
    costs_[cell] = nearest < 0 ? kFreeCost : kernel_[static_cast<std::size_t>(nearest)].cost;
}

bool Costmap::beside_map_wall(map::Cell cell) const {
    const int reach = static_cast<int>(std::floor(settings_.map_echo_tolerance_m / grid_.resolution() + 1e-9));
    for (int d_row = -reach; d_row <= reach; ++d_row)
        for (int d_column = -reach; d_column <= reach; ++d_column) {
            const map::Cell near{cell.column + d_column, cell.row + d_row};
            if (!grid_.contains(near) || obstacles_[index(near)] == kStatic) return true;
        }
    return false;
}

bool Costmap::apply_range(const RangeReading& reading) {
    const ConeCells cells = cone_cells(grid_, reading);
    cleared_.clear();
    marked_.clear();
    // A static cell is never marked, so clearing can never take a wall away.
    for (const map::Cell cell : cells.clear) {
        std::uint8_t& layer = obstacles_[index(cell)];
        if (layer == kSensed) {
            layer = kNone;
            cleared_.push_back(cell);
        }
    }
    // An echo the map explains (its arc comes within map_echo_tolerance_m of a wall of the map)
    // is that wall: the rest of its arc, in front of a wall seen at a slant, is free space.
    const bool explained = std::any_of(cells.mark.begin(), cells.mark.end(),
                                       [this](map::Cell cell) { return beside_map_wall(cell); });
    for (const map::Cell cell : explained ? std::vector<map::Cell>{} : cells.mark) {
        std::uint8_t& layer = obstacles_[index(cell)];
        if (layer == kNone) {
            layer = kSensed;
            marked_.push_back(cell);
        }
    }
    if (cleared_.empty() && marked_.empty()) return false;

    // Only the cells within the inflation radius of a change can change, and of those only
    // the ones whose nearest obstacle went, or that a new obstacle is nearer to: the others
    // keep theirs. Kernel entry k of a cell c points at c + offset(k); so the cells whose
    // entry k points at x are x - offset(k).
    for (const map::Cell gone : cleared_)
        for (std::size_t k = 0; k < kernel_.size(); ++k) {
            const map::Cell cell{gone.column - kernel_[k].d_column, gone.row - kernel_[k].d_row};
            // Its new nearest is no nearer: every entry before k was free (the mark pass below
            // sees to the ones just marked), so the search goes on from k.
            if (grid_.contains(cell) && nearest_[index(cell)] == static_cast<std::int32_t>(k))
                set_nearest(index(cell), nearest_obstacle(cell, k));
        }
    for (const map::Cell added : marked_)
        for (std::size_t k = 0; k < kernel_.size(); ++k) {
            const map::Cell cell{added.column - kernel_[k].d_column, added.row - kernel_[k].d_row};
            if (!grid_.contains(cell)) continue;
            const std::int32_t nearest = nearest_[index(cell)];
            // The kernel is sorted nearest first (ties in a fixed order): a smaller entry is a
            // nearer obstacle, the one a whole inflation would find.
            if (nearest < 0 || static_cast<std::int32_t>(k) < nearest) set_nearest(index(cell), static_cast<std::int32_t>(k));
        }
    ++revision_;
    return true;
}

bool Costmap::clear_sensed() {
    if (std::find(obstacles_.begin(), obstacles_.end(), kSensed) == obstacles_.end()) return false;
    std::replace(obstacles_.begin(), obstacles_.end(), std::uint8_t{kSensed}, std::uint8_t{kNone});
    inflate(0, 0, grid_.width() - 1, grid_.height() - 1);
    ++revision_;
    return true;
}

std::optional<ObstacleNear> Costmap::obstacle_near(map::Cell cell) const {
    if (!grid_.contains(cell)) return ObstacleNear{cell, grid_.center_of(cell), ObstacleKind::edge, 0.0};
    const std::int32_t nearest = nearest_[index(cell)];
    if (nearest < 0) return std::nullopt;
    const KernelCell& k = kernel_[static_cast<std::size_t>(nearest)];
    const map::Cell obstacle{cell.column + k.d_column, cell.row + k.d_row};
    ObstacleKind kind = ObstacleKind::edge;
    if (grid_.contains(obstacle)) {
        if (obstacles_[index(obstacle)] == kSensed)
            kind = ObstacleKind::sensed;
        else
            kind = grid_.occupancy(obstacle) == map::Occupancy::unknown ? ObstacleKind::unknown : ObstacleKind::wall;
    }
    return ObstacleNear{obstacle, grid_.center_of(obstacle), kind, k.distance_m};
}

std::optional<ObstacleNear> Costmap::obstacle_near_at(map::WorldPoint point) const {
    return obstacle_near(grid_.unbounded_cell_at(point));
}

std::string map_file_text(const map::OccupancyGrid& grid) {
    return grid.source().empty() ? std::string("the map") : grid.source().string();
}

std::string describe(const ObstacleNear& obstacle, const map::OccupancyGrid& grid) {
    const map::Cell cell = obstacle.cell;
    switch (obstacle.kind) {
    case ObstacleKind::wall:
        return fmt::format("the wall at pixel ({}, {}) of {}", cell.column, cell.row, map_file_text(grid));
    case ObstacleKind::unknown:
        return fmt::format("the unknown pixel ({}, {}) of {} (unknown cells are obstacles while allow_unknown is off)",
                           cell.column, cell.row, map_file_text(grid));
    case ObstacleKind::sensed:
        return fmt::format("an obstacle the range sensors saw at ({:.2f}, {:.2f})", obstacle.center.x, obstacle.center.y);
    case ObstacleKind::edge:
        break;
    }
    return "the edge of " + map_file_text(grid);
}

}  // namespace diddy::planning
