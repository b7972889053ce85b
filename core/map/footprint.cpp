#include "footprint.hpp"

#include "map_error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

namespace diddy::map {
namespace {

// Shapes that only touch (a robot flush against a wall) are apart; this much overlap, far
// below a cell, counts as touching, so rounding in the pose does not make a contact.
constexpr double kTouching = 1e-9;

struct Axis {
    double x;
    double y;
};

double dot(Axis a, double x, double y) { return a.x * x + a.y * y; }

// Separating-axis test of the footprint's rectangle against one cell's square: both are
// convex, so they overlap exactly when their projections overlap on each of the four edge
// directions.
bool overlaps(WorldPoint center, Axis along, Axis across, double half_length, double half_width, WorldPoint cell,
              double half_cell) {
    const double dx = cell.x - center.x;
    const double dy = cell.y - center.y;
    for (const Axis axis : {Axis{1.0, 0.0}, Axis{0.0, 1.0}, along, across}) {
        const double rectangle = half_length * std::abs(dot(axis, along.x, along.y)) +
                                 half_width * std::abs(dot(axis, across.x, across.y));
        const double square = half_cell * (std::abs(axis.x) + std::abs(axis.y));
        if (std::abs(dot(axis, dx, dy)) >= rectangle + square - kTouching) return false;
    }
    return true;
}

// The heading as a unit vector in (east, north): a compass bearing's sine is its east part.
Axis heading_of(const Pose& pose) {
    const double bearing = pose.bearing_deg * std::numbers::pi / 180.0;
    return {std::sin(bearing), std::cos(bearing)};
}

std::string fixed(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.2f", value);
    return text;
}

std::string point_text(double x, double y) { return "(" + fixed(x) + ", " + fixed(y) + ")"; }

// Calls visit(cell) for every cell cells_under() lists, in its order, without a list: the
// simulator asks where_blocked() at every step.
template <class Visit>
void visit_cells_under(const OccupancyGrid& grid, const Footprint& footprint, const Pose& pose, Visit&& visit) {
    const Axis along = heading_of(pose);
    const Axis across{-along.y, along.x};
    const double half_length = footprint.length / 2.0;
    const double half_width = footprint.width / 2.0;
    // The rectangle's axis-aligned bounding box bounds the cells to test.
    const double reach_x = half_length * std::abs(along.x) + half_width * std::abs(along.y);
    const double reach_y = half_length * std::abs(along.y) + half_width * std::abs(along.x);
    const Cell top_left = grid.unbounded_cell_at({pose.x - reach_x, pose.y + reach_y});
    const Cell bottom_right = grid.unbounded_cell_at({pose.x + reach_x, pose.y - reach_y});

    const WorldPoint center{pose.x, pose.y};
    const double half_cell = grid.resolution() / 2.0;
    for (int row = top_left.row; row <= bottom_right.row; ++row)
        for (int column = top_left.column; column <= bottom_right.column; ++column)
            if (overlaps(center, along, across, half_length, half_width, grid.center_of({column, row}), half_cell))
                visit(Cell{column, row});
}

}  // namespace

double Footprint::turning_reach_m() const { return std::hypot(length, width) / 2.0; }

bool footprints_overlap(const Footprint& footprint, const Pose& a, const Pose& b) {
    const double dx = b.x - a.x;
    const double dy = b.y - a.y;
    if (std::hypot(dx, dy) >= 2.0 * footprint.turning_reach_m()) return false;  // too far apart to touch
    const Axis a_along = heading_of(a);
    const Axis b_along = heading_of(b);
    const Axis a_across{-a_along.y, a_along.x};
    const Axis b_across{-b_along.y, b_along.x};
    const double half_length = footprint.length / 2.0;
    const double half_width = footprint.width / 2.0;
    // Separating axes of two rectangles: the four edge directions.
    auto radius = [&](Axis axis, Axis along, Axis across) {
        return half_length * std::abs(dot(axis, along.x, along.y)) +
               half_width * std::abs(dot(axis, across.x, across.y));
    };
    for (const Axis axis : {a_along, a_across, b_along, b_across}) {
        if (std::abs(dot(axis, dx, dy)) >= radius(axis, a_along, a_across) + radius(axis, b_along, b_across) - kTouching) {
            return false;
        }
    }
    return true;
}

std::vector<Cell> cells_under(const OccupancyGrid& grid, const Footprint& footprint, const Pose& pose) {
    std::vector<Cell> cells;
    visit_cells_under(grid, footprint, pose, [&](Cell cell) { cells.push_back(cell); });
    return cells;
}

std::optional<Blockage> where_blocked(const OccupancyGrid& grid, const Footprint& footprint, const Pose& pose) {
    std::optional<Blockage> nearest;
    double nearest_distance = 0.0;
    visit_cells_under(grid, footprint, pose, [&](Cell cell) {
        const Occupancy occupancy = grid.occupancy(cell);
        if (occupancy != Occupancy::occupied && occupancy != Occupancy::outside) return;
        const WorldPoint center = grid.center_of(cell);
        const double distance = std::hypot(center.x - pose.x, center.y - pose.y);
        if (!nearest || distance < nearest_distance) {
            nearest = Blockage{cell, center, occupancy};
            nearest_distance = distance;
        }
    });
    return nearest;
}

void check_start_pose(const OccupancyGrid& grid, const Footprint& footprint, const Pose& pose) {
    const std::optional<Blockage> blocked = where_blocked(grid, footprint, pose);
    if (!blocked) return;
    const std::string file = grid.source().empty() ? std::string("the map") : grid.source().string();
    const std::string start = "start pose " + point_text(pose.x, pose.y);
    if (blocked->occupancy == Occupancy::outside) {
        const WorldPoint low = grid.origin(), high = grid.far_corner();
        throw MapError(start + " puts the robot beyond the edge of " + file + ", which spans x " + fixed(low.x) +
                       " to " + fixed(high.x) + " and y " + fixed(low.y) + " to " + fixed(high.y) +
                       ": move start_x/start_y or use a larger map");
    }
    throw MapError(start + " is inside a wall at pixel (" + std::to_string(blocked->cell.column) + ", " +
                   std::to_string(blocked->cell.row) + ") of " + file + " (the cell at x, y " +
                   point_text(blocked->center.x, blocked->center.y) + "): move start_x/start_y or edit the map");
}

}  // namespace diddy::map
