#pragma once
// What a magnetometer on the robot measures: the Earth's field, given in the world frame
// [east, north, up], seen in the body frame (x forward, y left, z up). With no east component
// atan2(field_y, field_x) in degrees is the compass bearing; an east component shifts it by
// the declination atan2(east, north), as on a real compass.

#include <Eigen/Core>

namespace diddy::simulator {

// Rows: the body's forward, left and up axes in world coordinates (east, north, up).
Eigen::Matrix3d world_to_body(double bearing_deg);

Eigen::Vector3d body_field_ut(const Eigen::Vector3d& earth_field_enu_ut, double bearing_deg);

}  // namespace diddy::simulator
