#include "expected_range.hpp"

#include "cone_rays.hpp"  // diddy::map's
#include "grid_ray.hpp"   // diddy::map's

#include <diddy/bearing.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace diddy::pathfinder {
std::optional<ExpectedRange> expected_range(const map::OccupancyGrid& map, const Estimate& pose,
                                            const RangeMeasurement& sensor, double reach_m,
                                            const ExpectedRangeSettings& settings) {
    // The sensor's place and its beam's axis, as the costmap has them (range_observation.hpp).
    const planning::RangeReading beam = in_world(sensor, pose, settings.max_range_m);
    const map::WorldPoint at = beam.origin;
    // The world's angles run counter-clockwise from east; the compass bearing clockwise from north.
    const double heading = radians(90.0 - pose.bearing_deg);
    const double fx = std::cos(heading), fy = std::sin(heading);
    // How the sensor's place moves as the heading turns.
    const Eigen::Vector2d at_per_heading(-sensor.mount_x_m * fy - sensor.mount_y_m * fx,
                                         sensor.mount_x_m * fx - sensor.mount_y_m * fy);
    const double least_cos = std::cos(radians(settings.grazing_limit_deg));
    const double reach = std::min(reach_m, settings.max_range_m);
    const int rays = map::rays_across_cone(sensor.cone_deg, settings.max_range_m, map.resolution());
    std::optional<map::RayHit> nearest;
    double nearest_direction = 0.0;
    for (const double direction :
         map::cone_ray_directions(radians(90.0 - beam.bearing_deg), sensor.cone_deg, rays)) {
        const auto hit = map::cast_ray(map, at, direction, reach);
        if (!hit || hit->cos_incidence < least_cos) continue;
        if (!nearest || hit->distance_m < nearest->distance_m) {
            nearest = hit;
            nearest_direction = direction;
        }
    }
    if (!nearest || (nearest->normal.x == 0.0 && nearest->normal.y == 0.0)) return std::nullopt;

    const Eigen::Vector2d n(nearest->normal.x, nearest->normal.y);
    const Eigen::Vector2d u(std::cos(nearest_direction), std::sin(nearest_direction));
    const Eigen::Vector2d u_per_heading(-u.y(), u.x());
    const double n_u = n.dot(u);  // negative: the face looks back at the ray
    ExpectedRange expected;
    expected.range_m = nearest->distance_m;
    expected.per_pose.x() = -n.x() / n_u;
    expected.per_pose.y() = -n.y() / n_u;
    const double per_heading = -n.dot(at_per_heading) / n_u - expected.range_m * n.dot(u_per_heading) / n_u;
    expected.per_pose.z() = -per_heading;  // the bearing turns the other way round
    return expected;
}

}  // namespace diddy::pathfinder
