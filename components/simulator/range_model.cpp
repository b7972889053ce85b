#include "range_model.hpp"

#include "cone_rays.hpp"  // diddy::map's

#include <diddy/bearing.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace diddy::simulator {
std::optional<double> ConeView::nearest_m() const {
    if (echoes.empty()) return std::nullopt;
    return std::min_element(echoes.begin(), echoes.end(),
                            [](const ConeEcho& a, const ConeEcho& b) { return a.distance_m < b.distance_m; })
        ->distance_m;
}

ModuleInWorld module_in_world(const Pose& robot, const UltrasonicModule& module) {
    // The compass bearing is clockwise from north; the world's angles counter-clockwise from east.
    const double heading = radians(90.0 - robot.bearing_deg);
    const double forward_x = std::cos(heading);
    const double forward_y = std::sin(heading);
    // Left of forward is forward turned a quarter counter-clockwise: (-forward_y, forward_x).
    return {{robot.x_m + module.x_m * forward_x - module.y_m * forward_y,
             robot.y_m + module.x_m * forward_y + module.y_m * forward_x},
            heading + radians(module.yaw_deg)};
}

ConeView look(const map::OccupancyGrid& world, const Pose& robot, const UltrasonicModule& module,
              const RangeModelParameters& model, const RobotBodies* others) {
    const ModuleInWorld at = module_in_world(robot, module);
    const int rays = map::rays_across_cone(model.cone_deg, model.max_range_m, world.resolution());
    const double least_cos = std::cos(radians(model.grazing_limit_deg));
    ConeView view;
    view.echoes.reserve(static_cast<std::size_t>(rays));
    // The other robots this module could hear at all, found once for all its rays: in a fleet
    // most stand out of its cone. A ray's point at distance t lies at most t * sin(half the cone)
    // beside the axis and never behind the module; a body's points lie within its turning reach
    // of its centre.
    std::vector<map::Pose> near;
    if (others != nullptr) {
        const double body_reach = others->footprint.turning_reach_m();
        const double within = model.max_range_m + body_reach;
        const double beside = model.max_range_m * std::sin(radians(std::min(model.cone_deg, 180.0) / 2.0)) + body_reach;
        const double axis_x = std::cos(at.direction_rad), axis_y = std::sin(at.direction_rad);
        for (const map::Pose& body : others->poses) {
            const double away_x = body.x - at.position.x, away_y = body.y - at.position.y;
            const double along = away_x * axis_x + away_y * axis_y;
            const double across = away_x * axis_y - away_y * axis_x;
            if (away_x * away_x + away_y * away_y <= within * within && along >= -body_reach &&
                std::abs(across) <= beside)
                near.push_back(body);
        }
    }
    for (const double direction : map::cone_ray_directions(at.direction_rad, model.cone_deg, rays)) {
        auto hit = map::cast_ray(world, at.position, direction, model.max_range_m);
        if (!near.empty()) {
            const double reach = hit ? hit->distance_m : model.max_range_m;
            if (auto body = cast_ray_at_bodies(world, others->footprint, near, at.position, direction, reach)) {
                hit = body;  // a robot before the wall
            }
        }
        if (hit && hit->cos_incidence >= least_cos) view.echoes.push_back({hit->cell, hit->distance_m});
    }
    return view;
}

int32_t measured_echo_us(std::optional<double> distance_m, double noise_m, const RangeModelParameters& model) {
    if (!distance_m) return kNoEcho;
    const double noisy = *distance_m + noise_m;
    if (noisy > model.max_range_m) return kNoEcho;
    double reading = noisy;
    if (model.resolution_m > 0.0) reading = std::round(reading / model.resolution_m) * model.resolution_m;
    // Nearer than the minimum range the echo comes back while the module still sends its burst;
    // the first it can time is the minimum range's (the range component reads it as "this near
    // or nearer", never as free space).
    reading = std::max(reading, model.min_range_m);
    return static_cast<int32_t>(std::lround(reading * 1000.0 / kMillimetresPerEchoMicrosecond));
}

}  // namespace diddy::simulator
