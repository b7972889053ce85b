#pragma once
// The robot's footprint on a map: a rectangle centred on the robot's pose, its length along
// the heading, and the cells it covers there. The simulator asks it whether the robot touches
// a wall; the costmap will inflate the map by it.

#include "occupancy_grid.hpp"

#include <optional>
#include <vector>

namespace diddy::map {

// Where the robot stands, in the bus contract's units and frames (the simulator's): world x
// east, y north (metres), and the compass bearing it faces, 0 north, 90 east, clockwise.
struct Pose {
    double x = 0.0;
    double y = 0.0;
    double bearing_deg = 0.0;
};

struct Footprint {
    double length = 0.0;  // along the heading, metres
    double width = 0.0;   // across it

    // How far from the centre its corners reach when it turns in place: half the diagonal.
    double turning_reach_m() const;
};

// Every cell whose square overlaps the rectangle with a positive area (a rectangle that only
// touches a cell's edge does not cover it), cells beyond the map's edge included: the caller
// sees that the robot reaches out of the map. Row by row from the top, left to right.
std::vector<Cell> cells_under(const OccupancyGrid& grid, const Footprint& footprint, const Pose& pose);

// Whether two robots of this footprint, at `a` and at `b`, overlap with a positive area (two
// that only touch do not): the simulator's test for robots running into each other.
bool footprints_overlap(const Footprint& footprint, const Pose& a, const Pose& b);

// A cell under the footprint that the robot cannot stand on: occupied, or beyond the edge.
struct Blockage {
    Cell cell;
    WorldPoint center;    // the cell's centre in the world
    Occupancy occupancy;  // occupied or outside
};

// The blocked cell under the footprint nearest the pose's centre, or nullopt when the robot
// stands only on free and unknown cells. Unknown does not block: in the world's map it is a
// pixel nobody drew a wall on (the planner's costmap decides how it treats unknown cells).
std::optional<Blockage> where_blocked(const OccupancyGrid& grid, const Footprint& footprint, const Pose& pose);

// Throws MapError when the robot cannot start at `pose`: "start pose (x, y) is inside a wall
// at pixel (c, r) of FILE: move start_x/start_y or edit the map", or that it reaches beyond the
// map's edge.
void check_start_pose(const OccupancyGrid& grid, const Footprint& footprint, const Pose& pose);

}  // namespace diddy::map
