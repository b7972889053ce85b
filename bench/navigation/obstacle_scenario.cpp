#include "obstacle_scenario.hpp"

#include "footprint.hpp"
#include "grid_planner.hpp"
#include "shortest_route.hpp"

#include <cmath>
#include <vector>

namespace diddy::navigation {
namespace {

double distance(map::WorldPoint a, map::WorldPoint b) { return std::hypot(a.x - b.x, a.y - b.y); }

std::vector<map::Cell> standable_cells(const planning::Costmap& costmap) {
    std::vector<map::Cell> cells;
    for (int row = 0; row < costmap.grid().height(); ++row)
        for (int column = 0; column < costmap.grid().width(); ++column)
            if (!costmap.lethal({column, row})) cells.push_back({column, row});
    return cells;
}

// The point `along_m` metres along the polyline (clamped to its ends).
map::WorldPoint point_along(const std::vector<map::WorldPoint>& route, double along_m) {
    for (std::size_t i = 0; i + 1 < route.size(); ++i) {
        const double leg = distance(route[i], route[i + 1]);
        if (along_m <= leg && leg > 0.0) {
            const double t = along_m / leg;
            return {route[i].x + t * (route[i + 1].x - route[i].x), route[i].y + t * (route[i + 1].y - route[i].y)};
        }
        along_m -= leg;
    }
    return route.back();
}

}  // namespace

bool can_turn_in_place(const map::OccupancyGrid& grid, const map::Footprint& footprint, map::WorldPoint at) {
    // Turning, the footprint sweeps the disc its corners draw: no occupied cell (and no cell
    // beyond the map's edge) may come nearer the centre than they reach.
    const double reach = footprint.turning_reach_m();
    const double half = grid.resolution() / 2.0;
    const map::Cell centre = grid.unbounded_cell_at(at);
    const int cells = static_cast<int>(std::ceil(reach / grid.resolution())) + 1;
    for (int row = centre.row - cells; row <= centre.row + cells; ++row)
        for (int column = centre.column - cells; column <= centre.column + cells; ++column) {
            const map::Cell cell{column, row};
            if (grid.contains(cell) && grid.occupancy(cell) != map::Occupancy::occupied) continue;
            const map::WorldPoint middle = grid.center_of(cell);
            const double dx = std::max(0.0, std::abs(at.x - middle.x) - half);
            const double dy = std::max(0.0, std::abs(at.y - middle.y) - half);
            if (std::hypot(dx, dy) < reach) return false;
        }
    return true;
}

map::OccupancyGrid world_of(const map::OccupancyGrid& grid, const Scenario& scenario) {
    if (!scenario.box) return grid;
    return map::with_obstacles(grid, {*scenario.box});
}

std::optional<Scenario> sample_scenario(const planning::Costmap& costmap, std::mt19937_64& random, bool with_box,
                                        const ScenarioSettings& settings) {
    const std::vector<map::Cell> cells = standable_cells(costmap);
    if (cells.empty()) return std::nullopt;
    std::uniform_int_distribution<std::size_t> pick(0, cells.size() - 1);
    std::uniform_real_distribution<double> within(-0.5, 0.5);
    std::uniform_real_distribution<double> bearing(0.0, 360.0);
    const map::OccupancyGrid& grid = costmap.grid();
    const auto place = [&] {
        const map::WorldPoint centre = grid.center_of(cells[pick(random)]);
        return map::WorldPoint{centre.x + within(random) * grid.resolution(), centre.y + within(random) * grid.resolution()};
    };
    const double least_apart = with_box ? std::max(settings.min_distance_m, 2.0 * settings.box_clearance_m)
                                        : settings.min_distance_m;
    for (int attempt = 0; attempt < settings.attempts; ++attempt) {
        Scenario scenario;
        scenario.start = place();
        scenario.goal = place();
        scenario.start_bearing_deg = bearing(random);
        if (distance(scenario.start, scenario.goal) < least_apart) continue;
        // The robot turns in place before it sets off: a start in a free cell but off its
        // centre, nearer a wall than its corners reach, would touch the wall turning.
        if (!can_turn_in_place(grid, costmap.footprint(), scenario.start)) continue;
        const planning::PlanResult plan = planning::plan_route(costmap, scenario.start, scenario.goal);
        if (!plan.route) continue;
        scenario.planned_m = plan.route->length_m;
        if (with_box) {
            // Across the planned route, somewhere along it that is far enough from both ends.
            const double free_m = plan.route->length_m - 2.0 * settings.box_clearance_m;
            if (free_m <= 0.0) continue;
            std::uniform_real_distribution<double> along(settings.box_clearance_m, settings.box_clearance_m + free_m);
            const map::WorldPoint centre = point_along(plan.route->waypoints, along(random));
            if (distance(centre, scenario.start) < settings.box_clearance_m ||
                distance(centre, scenario.goal) < settings.box_clearance_m) {
                continue;
            }
            const double half = settings.box_side_m / 2.0;
            const map::Box box{"obstacle-1", centre.x - half, centre.y - half, centre.x + half, centre.y + half};
            if (map::box_problem(grid, box)) continue;
            scenario.box = box;
            const planning::Costmap world(world_of(grid, scenario), costmap.footprint(), costmap.settings());
            if (world.lethal_at(scenario.start) || world.lethal_at(scenario.goal)) continue;
            const auto shortest = planning::shortest_route(world, scenario.start, scenario.goal);
            if (!shortest) continue;  // the box closes every way: not this benchmark's question
            scenario.shortest_grid_m = shortest->grid_m;
            scenario.shortest_any_angle_m = shortest->any_angle_m;
        } else {
            const auto shortest = planning::shortest_route(costmap, scenario.start, scenario.goal);
            if (!shortest) continue;
            scenario.shortest_grid_m = shortest->grid_m;
            scenario.shortest_any_angle_m = shortest->any_angle_m;
        }
        return scenario;
    }
    return std::nullopt;
}

}  // namespace diddy::navigation
