#pragma once
// What a range sensor should read on the map where the estimate says the robot is, and how that
// reading changes with the pose: the measurement model by which range readings correct the fused
// estimate (localisation against the map, map_localisation.hpp).
//
// The module hears the nearest surface in its cone that sends the pulse back: the cone's rays
// (core/map/cone_rays.hpp, as many as the simulator casts) go to the first wall cell each, and a
// ray meeting its wall further from the normal than the grazing limit brings nothing back. Of
// the others the nearest is the reading. Its change with the pose is that ray's against its wall's
// face (a plane, n . q = c): for the sensor at p and the ray along u, the range r = (c - n . p) /
// (n . u), so moving the robot by dp changes r by -n . dp / (n . u), and turning it turns both p
// (the mount is off the centre) and u.

#include "estimate.hpp"
#include "range_observation.hpp"

#include "occupancy_grid.hpp"  // diddy::map's

#include <Eigen/Core>

#include <optional>

namespace diddy::pathfinder {

struct ExpectedRangeSettings {
    double max_range_m = 4.0;          // the sensor's reach: the fan's rays are spread for it
    double grazing_limit_deg = 45.0;   // the HC-SR04's, as the simulator's range model
};

struct ExpectedRange {
    double range_m = 0.0;
    // d range / d (x m, y m, compass bearing rad).
    Eigen::Vector3d per_pose = Eigen::Vector3d::Zero();
};

// Nothing echoes within `reach_m` (at most max_range_m), or the sensor is inside a wall: nullopt.
std::optional<ExpectedRange> expected_range(const map::OccupancyGrid& map, const Estimate& pose,
                                            const RangeMeasurement& sensor, double reach_m,
                                            const ExpectedRangeSettings& settings);

}  // namespace diddy::pathfinder
