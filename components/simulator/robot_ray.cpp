#include "robot_ray.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace diddy::simulator {
namespace {

// The ray's entry into one rectangle, in the rectangle's own frame (x along its heading, y to
// its left): the slab method. nullopt when it misses, or starts inside.
std::optional<map::RayHit> enter(const map::Footprint& footprint, const map::Pose& body, map::WorldPoint origin,
                            double dx, double dy, double max_distance_m) {
    const double bearing = body.bearing_deg * std::numbers::pi / 180.0;
    const double along_x = std::sin(bearing), along_y = std::cos(bearing);  // the heading in (east, north)
    const double ox = origin.x - body.x, oy = origin.y - body.y;
    // Into the body's frame: along the heading, and across it to the left.
    const double start[2] = {ox * along_x + oy * along_y, -ox * along_y + oy * along_x};
    const double direction[2] = {dx * along_x + dy * along_y, -dx * along_y + dy * along_x};
    const double half[2] = {footprint.length / 2.0, footprint.width / 2.0};
    if (std::abs(start[0]) < half[0] && std::abs(start[1]) < half[1]) return std::nullopt;  // inside: itself
    double entry = -std::numeric_limits<double>::infinity();
    double exit = std::numeric_limits<double>::infinity();
    int entry_axis = 0;
    for (int axis = 0; axis < 2; ++axis) {
        if (std::abs(direction[axis]) < 1e-12) {
            if (std::abs(start[axis]) >= half[axis]) return std::nullopt;  // parallel, outside the slab
            continue;
        }
        double near = (-half[axis] - start[axis]) / direction[axis];
        double far = (half[axis] - start[axis]) / direction[axis];
        if (near > far) std::swap(near, far);
        if (near > entry) {
            entry = near;
            entry_axis = axis;
        }
        exit = std::min(exit, far);
    }
    if (entry > exit || entry < 0.0 || entry > max_distance_m) return std::nullopt;
    map::RayHit hit;
    hit.distance_m = entry;
    hit.cos_incidence = std::abs(direction[entry_axis]);  // the face's normal is that axis
    // Back towards the ray, in the body's frame; then turned into the world's.
    const double sign = direction[entry_axis] > 0.0 ? -1.0 : 1.0;
    const double normal[2] = {entry_axis == 0 ? sign : 0.0, entry_axis == 1 ? sign : 0.0};
    hit.normal = {normal[0] * along_x - normal[1] * along_y, normal[0] * along_y + normal[1] * along_x};
    return hit;
}

}  // namespace

std::optional<map::RayHit> cast_ray_at_bodies(const map::OccupancyGrid& grid, const map::Footprint& footprint,
                                         const std::vector<map::Pose>& bodies, map::WorldPoint origin,
                                         double direction_rad, double max_distance_m) {
    const double dx = std::cos(direction_rad), dy = std::sin(direction_rad);
    const double reach = footprint.turning_reach_m();
    std::optional<map::RayHit> nearest;
    for (const map::Pose& body : bodies) {
        // Beyond the range plus the body's reach, it cannot be met (squared: no root for each of
        // a fleet's robots, ray after ray).
        const double away_x = body.x - origin.x, away_y = body.y - origin.y, within = max_distance_m + reach;
        if (away_x * away_x + away_y * away_y > within * within) continue;
        auto hit = enter(footprint, body, origin, dx, dy, nearest ? nearest->distance_m : max_distance_m);
        if (hit) nearest = hit;
    }
    if (nearest) {
        nearest->cell = grid.unbounded_cell_at({origin.x + dx * nearest->distance_m, origin.y + dy * nearest->distance_m});
    }
    return nearest;
}

}  // namespace diddy::simulator
