#pragma once
// How the costmap turns obstacles into costs for the robot's centre, in the spirit of Nav2's
// inflation layer (costmap_2d): lethal within a radius of an obstacle (Nav2: the footprint's
// inscribed radius; here by default the reach of its corners turning), then an exponential
// decay up to the inflation radius. The defaults suit a DiddyBorg
// (0.24 m x 0.20 m) on the shipped 0.05 m maps, where the warehouse's aisles are 0.50 m wide.

namespace diddy::planning {

struct CostmapSettings {
    // How near an obstacle the robot's centre may not come, centre to cell centre. 0: half
    // the footprint's diagonal plus half a cell (0.181 m for the DiddyBorg on a 0.05 m map),
    // so that the robot can turn in place anywhere on a route without a corner touching (it
    // turns at every corner of the route; see turning_radius_m()).
    // Nav2's inflation layer takes the inscribed radius (half the smaller side, 0.10 m), which
    // lets the robot into narrower gaps but lets its corners touch when it turns there.
    double lethal_radius_m = 0.0;
    // An echo whose arc comes this near a wall of the map is that wall, seen: it marks nothing,
    // so that a goal or an aisle beside a wall is not closed by the wall's own echo (the arc
    // of a reading lands in the free cells in front of the wall's face, the more so for a wall
    // seen at a slant). 0: every echo marks.
    double map_echo_tolerance_m = 0.10;
    // Beyond the inscribed radius, cells up to this far (metres, cell centre to obstacle cell
    // centre) from an obstacle cost something; further, nothing. Nav2's default is 0.55 m for
    // larger robots; 0.30 m keeps the middle of a 0.50 m aisle cheap.
    double inflation_radius_m = 0.30;
    // How fast the cost falls beyond the lethal radius, per metre: the cost at distance d is
    // kInscribedCost-1 times exp(-cost_scaling_per_m * (d - lethal radius)). Nav2's default is
    // 10 beyond its inscribed radius; beyond the turning radius 10 makes the middle of a 0.50 m
    // aisle (0.07 m beyond it) so dear that a route to the aisle's other end goes round the
    // shelves instead, 1.5 times as long.
    double cost_scaling_per_m = 15.0;
    // An unknown map cell (-1): free for the planner (true, as ROS's allow_unknown), or an
    // obstacle that is inflated like a wall (false).
    bool allow_unknown = true;
};

}  // namespace diddy::planning
