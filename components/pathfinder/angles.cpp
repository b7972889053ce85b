#include "angles.hpp"

#include <cmath>
#include <numbers>

namespace diddy::pathfinder {

double bearing_towards_deg(double from_x, double from_y, double to_x, double to_y) {
    const double east = to_x - from_x;
    const double north = to_y - from_y;
    return wrap_bearing_deg(std::atan2(east, north) * 180.0 / std::numbers::pi);
}

}  // namespace diddy::pathfinder
