#pragma once
// A long drive for localisation against the map: round the warehouse (maps/warehouse.yaml) on
// realistic sensors ("xloborg") with the DiddyBorg's four HC-SR04s, east along the road under
// the shelves, north up aisle 8, west along the cross aisle, south down aisle 1 and east along
// the road again: some 30 m, ten minutes of robot time. The localisation benchmark
// (diddy-nav-bench --localisation) and its test (tests/unit/pathfinder) run it, with the
// pathfinder's `localise` on and off.

#include "navigation_trial.hpp"

#include <cstdint>
#include <string>

namespace diddy::navigation {

// `maps_dir`: the shipped maps' folder. `pathfinder_lines`: more [pathfinder] keys.
TrialSettings warehouse_round(const std::string& maps_dir, uint64_t seed, bool localise,
                              const std::string& pathfinder_lines = "");

}  // namespace diddy::navigation
