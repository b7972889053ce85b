#include "route_planner.hpp"

#include <algorithm>
#include <cmath>

namespace diddy::pathfinder {

RoutePlanner::RoutePlanner(const PlanningSettings& settings)
    : settings_(settings), costmap_(*settings.map, settings.footprint, settings.costmap) {}

std::optional<map::WorldPoint> RoutePlanner::way_out(map::WorldPoint from) const {
    const map::OccupancyGrid& grid = costmap_.grid();
    const map::Cell here = grid.unbounded_cell_at(from);
    if (!costmap_.lethal(here) || costmap_.is_obstacle(here)) return std::nullopt;
    const int reach = static_cast<int>(std::ceil(kWayOutM / grid.resolution()));
    std::optional<map::WorldPoint> best;
    double best_m = kWayOutM;
    for (int row = here.row - reach; row <= here.row + reach; ++row)
        for (int column = here.column - reach; column <= here.column + reach; ++column) {
            if (costmap_.lethal({column, row})) continue;
            const map::WorldPoint centre = grid.center_of({column, row});
            const double distance = std::hypot(centre.x - from.x, centre.y - from.y);
            if (distance <= best_m) {
                best = centre;
                best_m = distance;
            }
        }
    return best;
}

std::variant<std::vector<Waypoint>, std::string> RoutePlanner::plan(map::WorldPoint from, const Waypoint& goal) const {
    std::vector<Waypoint> waypoints;
    if (const auto out = way_out(from)) {
        waypoints.push_back({out->x, out->y, 0, true});
        from = *out;
    }
    const planning::PlanResult result = planning::plan_route(costmap_, from, {goal.x, goal.y}, settings_.planner);
    if (!result.route) return result.refusal->message;
    const auto& points = result.route->waypoints;  // the start first: the robot is there
    for (std::size_t i = 1; i < points.size(); ++i) {
        const map::WorldPoint a = points[i - 1], b = points[i];
        const int parts = std::max(1, static_cast<int>(std::ceil(std::hypot(b.x - a.x, b.y - a.y) / settings_.max_leg_m)));
        for (int part = 1; part <= parts; ++part) {
            const double t = static_cast<double>(part) / parts;
            waypoints.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), 0, true});
        }
    }
    waypoints.pop_back();  // the goal's own, below
    Waypoint last = goal;
    last.via = false;
    waypoints.push_back(last);
    return waypoints;
}

bool RoutePlanner::observe(const RangeMeasurement& measurement, const Estimate& estimate) {
    return costmap_.apply_range(in_world(measurement, estimate, settings_.max_range_m));
}

std::optional<planning::BlockedLeg> RoutePlanner::blocked(map::WorldPoint from, const std::deque<Waypoint>& route) const {
    if (route.empty()) return std::nullopt;
    std::vector<map::WorldPoint> points{from};
    for (const Waypoint& waypoint : route) points.push_back({waypoint.x, waypoint.y});
    return planning::route_blocked(points, costmap_);
}

}  // namespace diddy::pathfinder
