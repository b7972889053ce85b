#include "magnetometer_model.hpp"

#include <cmath>
#include <numbers>

namespace diddy::simulator {

Eigen::Matrix3d world_to_body(double bearing_deg) {
    const double bearing = bearing_deg * std::numbers::pi / 180.0;
    const double s = std::sin(bearing);
    const double c = std::cos(bearing);
    Eigen::Matrix3d rows;
    rows << s, c, 0.0,   // forward: the compass bearing's direction
        -c, s, 0.0,      // left: forward turned 90 degrees counter-clockwise
        0.0, 0.0, 1.0;   // up
    return rows;
}

Eigen::Vector3d body_field_ut(const Eigen::Vector3d& earth_field_enu_ut, double bearing_deg) {
    return world_to_body(bearing_deg) * earth_field_enu_ut;
}

}  // namespace diddy::simulator
