#pragma once
// Planning, for a pathfinder with a map ([pathfinder] map): the costmap (the map inflated by
// the robot's footprint, with what the range sensors marked and cleared) and routes on it
// (diddy::planning, core/planning). The Pathfinder asks it for a route when a goal comes, and
// again when a range reading changes the costmap under the route still to drive.

#include "estimate.hpp"
#include "range_observation.hpp"
#include "route.hpp"

#include "costmap.hpp"       // diddy::planning's
#include "grid_planner.hpp"  // diddy::planning's

#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace diddy::pathfinder {

struct PlanningSettings {
    std::shared_ptr<const map::OccupancyGrid> map;  // none: no planning, straight lines as the thesis drove
    std::string map_file;                           // as configured, for messages and DIDDY_COSTMAP
    map::Footprint footprint{0.24, 0.20};           // the DiddyBorg's, as the simulator's
    planning::CostmapSettings costmap;
    planning::PlannerSettings planner = clear_of_walls();
    double max_range_m = 4.0;  // what a cone with no echo clears to, at most
    // Legs longer than this are cut into equal parts: the thesis's control rule drives on while
    // the bearing is within bearing_margin_deg (5), so on a long leg the robot drifts sideways by
    // up to sin(5 deg) of its length; re-aimed every 0.5 m it stays within about 4 cm.
    double max_leg_m = 0.5;

    // The planner's defaults, with shortcuts kept further from walls than its own: a cost of
    // 64 is about 0.27 m from an obstacle cell at the default inflation, 0.09 m more than the
    // lethal radius, so that an estimate a few centimetres off still turns clear of a corner.
    static planning::PlannerSettings clear_of_walls() {
        planning::PlannerSettings settings;
        settings.shortcut_cost_limit = 64;
        return settings;
    }
};

class RoutePlanner {
public:
    explicit RoutePlanner(const PlanningSettings& settings);

    // The waypoints from `from` to `goal`: the corners on the way (via, no request id), then the
    // goal itself (with the goal's request id). Or why not, with the fix. A `from` within the
    // lethal radius of an obstacle but not in one (the estimate drifted there, or the sensors
    // marked something beside the robot) plans from way_out(), reached first.
    std::variant<std::vector<Waypoint>, std::string> plan(map::WorldPoint from, const Waypoint& goal) const;

    // For a `from` that is lethal but no obstacle: the nearest cell centre that is not lethal,
    // within kWayOutM (straight there, the robot leaves the band it may not plan in). None when
    // `from` is not lethal, or is in an obstacle, or no such cell is that near.
    static constexpr double kWayOutM = 0.10;
    std::optional<map::WorldPoint> way_out(map::WorldPoint from) const;

    // Marks and clears the costmap with a range measurement taken at `estimate`; true when a
    // cell's obstacle changed.
    bool observe(const RangeMeasurement& measurement, const Estimate& estimate);

    // The first leg of the route still to drive, from `from` through `route`, that the costmap
    // now blocks.
    std::optional<planning::BlockedLeg> blocked(map::WorldPoint from, const std::deque<Waypoint>& route) const;

    const planning::Costmap& costmap() const { return costmap_; }
    const PlanningSettings& settings() const { return settings_; }

private:
    PlanningSettings settings_;
    planning::Costmap costmap_;
};

}  // namespace diddy::pathfinder
