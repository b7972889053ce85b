#include "range_cone.hpp"

#include "cone_rays.hpp"  // diddy::map's
#include "grid_ray.hpp"   // diddy::map's

#include <algorithm>
#include <cmath>
#include <numbers>

namespace diddy::planning {
namespace {

using map::Cell;
using map::WorldPoint;

constexpr double kDegree = std::numbers::pi / 180.0;

// A compass bearing as a unit vector (east, north): its sine is the east part.
WorldPoint direction(double bearing_deg) {
    return {std::sin(bearing_deg * kDegree), std::cos(bearing_deg * kDegree)};
}

struct Bounds {
    double x_min, y_min, x_max, y_max;
    void add(WorldPoint p) {
        x_min = std::min(x_min, p.x);
        y_min = std::min(y_min, p.y);
        x_max = std::max(x_max, p.x);
        y_max = std::max(y_max, p.y);
    }
};

// The sector's bounding box: its apex, the arc's ends, and the arc's points due north, east,
// south and west when the cone spans them.
Bounds sector_bounds(const RangeReading& reading, double reach) {
    const WorldPoint o = reading.origin;
    Bounds bounds{o.x, o.y, o.x, o.y};
    const double half = reading.cone_deg / 2.0;
    const auto at = [&](double bearing_deg) {
        const WorldPoint d = direction(bearing_deg);
        return WorldPoint{o.x + reach * d.x, o.y + reach * d.y};
    };
    bounds.add(at(reading.bearing_deg - half));
    bounds.add(at(reading.bearing_deg + half));
    for (double cardinal = 0.0; cardinal < 360.0; cardinal += 90.0) {
        const double off = std::remainder(cardinal - reading.bearing_deg, 360.0);
        if (std::abs(off) <= half) bounds.add(at(cardinal));
    }
    return bounds;
}

// How far the map lets a pulse go across the cone: the fan of rays the simulator casts
// (cone_rays.hpp), each to the first wall of the map or the reach. A cell behind a wall is not
// seen, echo or none: a shelf between the sensor and a box it marked before must not clear the
// box (with no echo the cone would otherwise be cleared to 4 m, through the shelf).
class MapShadow {
public:
    MapShadow(const map::OccupancyGrid& grid, const RangeReading& reading, double reach) : origin_(reading.origin) {
        const int rays = map::rays_across_cone(reading.cone_deg, reach, grid.resolution());
        const std::vector<double> directions =
            map::cone_ray_directions((90.0 - reading.bearing_deg) * kDegree, reading.cone_deg, rays);
        first_rad_ = directions.front();
        between_rad_ = (directions.back() - directions.front()) / (rays - 1);
        for (double direction : directions) {
            const auto hit = map::cast_ray(grid, origin_, direction, reach);
            open_m_.push_back(hit ? hit->distance_m : reach);
        }
        nearest_wall_m_ = *std::min_element(open_m_.begin(), open_m_.end());
    }

    // Whether the map leaves the point, this far from the sensor, in sight: nearer than the
    // walls that the two rays beside it meet.
    bool in_sight(WorldPoint point, double distance_m) const {
        if (distance_m <= nearest_wall_m_) return true;  // most cells: no angle to work out
        const double off = std::remainder(std::atan2(point.y - origin_.y, point.x - origin_.x) - first_rad_,
                                          2.0 * std::numbers::pi);
        const double at = std::clamp(off / between_rad_, 0.0, static_cast<double>(open_m_.size() - 1));
        const auto below = static_cast<std::size_t>(std::floor(at));
        const std::size_t above = std::min(below + 1, open_m_.size() - 1);
        return distance_m <= std::min(open_m_[below], open_m_[above]);
    }

private:
    WorldPoint origin_;
    double first_rad_ = 0.0;
    double between_rad_ = 0.0;
    std::vector<double> open_m_;  // per ray, the distance to the map's first wall (or the reach)
    double nearest_wall_m_ = 0.0;  // the least of them
};

}  // namespace

RangeReading reading_from_robot(const map::Pose& robot, const SensorMount& mount, double range_m, bool echo,
                                double cone_deg, double max_range_m) {
    // Forward is the robot's bearing as (east, north); left is forward turned a quarter
    // counter-clockwise.
    const WorldPoint forward = direction(robot.bearing_deg);
    const WorldPoint left{-forward.y, forward.x};
    const WorldPoint origin{robot.x + mount.forward_m * forward.x + mount.left_m * left.x,
                            robot.y + mount.forward_m * forward.y + mount.left_m * left.y};
    // A counter-clockwise yaw lowers the compass bearing; kept in [0, 360) as the bus's are.
    double bearing = std::fmod(robot.bearing_deg - mount.yaw_deg, 360.0);
    if (bearing < 0.0) bearing += 360.0;
    return RangeReading{origin, bearing, cone_deg, range_m, echo, max_range_m};
}

ConeCells cone_cells(const map::OccupancyGrid& grid, const RangeReading& reading) {
    ConeCells cells;
    const bool marks = reading.echo && reading.range_m <= reading.max_range_m;
    const double reach = marks ? reading.range_m : reading.max_range_m;
    if (!(reach > 0.0) || !(reading.cone_deg > 0.0)) return cells;
    const double resolution = grid.resolution();

    // The arc, sampled at a quarter of a cell, so no cell it passes through is skipped.
    if (marks) {
        const double width = reading.cone_deg * kDegree;
        const int steps = std::max(1, static_cast<int>(std::ceil(width * reading.range_m / (resolution / 4.0))));
        const double first = reading.bearing_deg - reading.cone_deg / 2.0;
        for (int i = 0; i <= steps; ++i) {
            const WorldPoint d = direction(first + reading.cone_deg * i / steps);
            const auto cell = grid.cell_at({reading.origin.x + reading.range_m * d.x, reading.origin.y + reading.range_m * d.y});
            if (cell && std::find(cells.mark.begin(), cells.mark.end(), *cell) == cells.mark.end())
                cells.mark.push_back(*cell);
        }
    }

    // Inside the cone: the angle to the axis is at most half the width, i.e. the projection on
    // the axis is at least the distance times its cosine (no angle to wrap).
    const WorldPoint axis = direction(reading.bearing_deg);
    const double cos_half = std::cos(reading.cone_deg / 2.0 * kDegree);
    // The axis crosses a cell when the cell's centre is at most this far from it: a square's
    // half extent across the axis. Near its apex a narrow cone holds no cell's centre at all,
    // yet the beam went through the cells along its axis.
    // (A hair more, so an axis along a grid line takes the cells on both sides of it.)
    const double axis_reach = resolution / 2.0 * (std::abs(axis.x) + std::abs(axis.y)) + 1e-9;
    const Bounds bounds = sector_bounds(reading, reach);
    const Cell top_left = grid.unbounded_cell_at({bounds.x_min, bounds.y_max});
    const Cell bottom_right = grid.unbounded_cell_at({bounds.x_max, bounds.y_min});
    const Cell own = grid.unbounded_cell_at(reading.origin);
    // Squared distances: no square root for each of the thousands of cells in a long cone's box.
    const double reach_squared = reach * reach;
    const double cos_half_squared = cos_half * cos_half;
    const double arc_band = std::max(0.0, reach - resolution * std::numbers::sqrt2 / 2.0);
    const double arc_band_squared = arc_band * arc_band;
    const MapShadow shadow(grid, reading, reach);
    for (int row = std::max(0, top_left.row); row <= std::min(grid.height() - 1, bottom_right.row); ++row) {
        for (int column = std::max(0, top_left.column); column <= std::min(grid.width() - 1, bottom_right.column);
             ++column) {
            const Cell cell{column, row};
            const WorldPoint c = grid.center_of(cell);
            const double dx = c.x - reading.origin.x;
            const double dy = c.y - reading.origin.y;
            const double squared = dx * dx + dy * dy;
            const double along = dx * axis.x + dy * axis.y;
            // along >= distance * cos(half), both sides squared (for a cone narrower than 180).
            const bool in_cone = squared < reach_squared && along >= 0.0 && along * along >= squared * cos_half_squared;
            const bool on_axis = along >= 0.0 && along < reach && std::abs(axis.x * dy - axis.y * dx) <= axis_reach;
            if (!(cell == own || in_cone || on_axis)) continue;
            // Only a cell within half its diagonal of the arc can hold a point of it.
            const bool near_arc = marks && squared >= arc_band_squared;
            if (near_arc && std::find(cells.mark.begin(), cells.mark.end(), cell) != cells.mark.end()) continue;
            if (cell != own && !shadow.in_sight(c, std::sqrt(squared))) continue;
            cells.clear.push_back(cell);
        }
    }
    return cells;
}

}  // namespace diddy::planning
