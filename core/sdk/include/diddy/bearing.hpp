#pragma once
// Compass bearings (bus contract): degrees, 0 = north (+y), 90 = east (+x), clockwise positive.

#include <cmath>

namespace diddy {

// The same direction in [0, 360).
inline double wrap_bearing_deg(double bearing_deg) {
    double wrapped = std::fmod(bearing_deg, 360.0);
    if (wrapped < 0.0) {
        wrapped += 360.0;
    }
    // -1e-17 + 360 rounds to 360, which is north again.
    if (wrapped >= 360.0) {
        wrapped = 0.0;
    }
    return wrapped;
}

// The same turn in (-180, 180]: negative turns left (counter-clockwise), positive turns right.
inline double wrap_turn_deg(double turn_deg) {
    const double wrapped = wrap_bearing_deg(turn_deg);
    return wrapped > 180.0 ? wrapped - 360.0 : wrapped;
}

}  // namespace diddy
