#pragma once
// The planning keys of a pathfinder's config table ([pathfinder] map and the costmap's, the
// planner's, localisation's and the safety layer's settings, docs/configuration.md); a map that
// cannot be read or a start inside a wall throws diddy::ConfigError with the file, the line or
// the pixel, and the fix.

#include "back_off.hpp"
#include "map_localisation.hpp"
#include "route_planner.hpp"
#include "safety_stop.hpp"

#include <diddy/config.hpp>

namespace diddy::pathfinder {

// `start` is the estimate's, checked on the map with the footprint.
PlanningSettings planning_from_config(const Config& config, const StartPose& start);
SafetySettings safety_from_config(const Config& config);
// `max_range_m`: the planning's range_max_m, the sensors' reach the expected ranges are cast to.
MapLocalisationSettings localisation_from_config(const Config& config, double max_range_m);
// `braking_mps2`: the motor model's, so that a back-off ends where the robot stops.
BackOffSettings back_off_from_config(const Config& config, double braking_mps2);

}  // namespace diddy::pathfinder
