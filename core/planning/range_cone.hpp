#pragma once
// What one range reading says about the cells in its cone: an ultrasonic module (HC-SR04) hears
// the nearest surface anywhere in a cone, so every cell in the cone nearer than the range is
// empty and something stands somewhere on the arc at the range; with no echo the cone is empty
// out to the sensor's maximum range. The costmap's obstacle layer applies it (costmap.hpp).

#include "footprint.hpp"       // diddy::map's Pose
#include "occupancy_grid.hpp"  // diddy::map's

#include <vector>

namespace diddy::planning {

struct RangeReading {
    map::WorldPoint origin;    // the sensor in the world (x east, y north, metres)
    double bearing_deg = 0.0;  // the beam's axis, compass convention: 0 north, 90 east, clockwise
    double cone_deg = 15.0;    // the cone's full width (the HC-SR04's datasheet: 15 degrees)
    double range_m = 0.0;      // what it read; used only with an echo
    bool echo = false;         // false: nothing heard out to max_range_m
    double max_range_m = 4.0;  // the sensor's reach (the HC-SR04: 4 m)
};

// Where a sensor sits on the robot, as the range measurements' loads give it (mount_x,
// mount_y, mount_yaw in diddy/load_names.hpp): metres forward and left of the robot's centre,
// and degrees from forward, counter-clockwise.
struct SensorMount {
    double forward_m = 0.0;
    double left_m = 0.0;
    double yaw_deg = 0.0;
};

// The reading's origin and bearing in the world for a robot at `robot`: the mount turned by
// the robot's bearing; the other fields as given.
RangeReading reading_from_robot(const map::Pose& robot, const SensorMount& mount, double range_m, bool echo,
                                double cone_deg = 15.0, double max_range_m = 4.0);

struct ConeCells {
    std::vector<map::Cell> clear;  // seen empty: centre inside the cone, nearer than the range
    std::vector<map::Cell> mark;   // on the arc at the range (an echo within max_range_m only)
};

// The cells of `grid` the reading clears and marks, each inside the grid, the two lists
// disjoint (a cell the arc passes through is marked, not cleared). A cell is cleared when its
// centre lies inside the cone (within half the cone's width of the axis) nearer than the range
// (max_range_m without an echo, or for an echo beyond it), or when the axis passes through it
// before the range; the sensor's own cell is cleared. A cell behind a wall of `grid` (the map)
// is not cleared: farther than the walls the cone's rays beside it meet. A cell is marked when
// the arc at the range passes through it.
ConeCells cone_cells(const map::OccupancyGrid& grid, const RangeReading& reading);

}  // namespace diddy::planning
