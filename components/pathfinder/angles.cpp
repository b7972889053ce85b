#include "angles.hpp"

#include <cmath>
#include <numbers>

namespace diddy::pathfinder {

double wrap_bearing_deg(double bearing_deg) {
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

double wrap_turn_deg(double turn_deg) {
    const double wrapped = wrap_bearing_deg(turn_deg);
    return wrapped > 180.0 ? wrapped - 360.0 : wrapped;
}

double bearing_towards_deg(double from_x, double from_y, double to_x, double to_y) {
    const double east = to_x - from_x;
    const double north = to_y - from_y;
    return wrap_bearing_deg(std::atan2(east, north) * 180.0 / std::numbers::pi);
}

}  // namespace diddy::pathfinder
