#pragma once
// Compass bearings (bus contract): degrees, 0 = north (+y), 90 = east (+x), clockwise positive.
// Wrapping a bearing or a turn is the SDK's (diddy/bearing.hpp).

#include <diddy/bearing.hpp>

namespace diddy::pathfinder {

// The compass bearing of the straight line from (from_x, from_y) to (to_x, to_y), in [0, 360).
// atan2 of (east, north) gets every quadrant right, which the thesis's arcTan/pi did not.
double bearing_towards_deg(double from_x, double from_y, double to_x, double to_y);

}  // namespace diddy::pathfinder
