#pragma once
// The magnetometer's conversion: the compass bearing of a raw field reading (thesis 8.1.5).
// Compass convention (0 north, 90 east, clockwise) from the horizontal field in the body frame
// (x forward, y left): atan2(y, x) of (field - offset) * scale, plus the declination. No tilt
// compensation: the robot drives on the flat, so z plays no part. The component and the
// benchmarks' in-process loops (bench/limit, bench/navigation) take it from here.

#include "magnetometer_calibration.hpp"

#include <optional>

namespace diddy::magnetometer {

// The bearing in [0, 360) degrees; none when the calibrated horizontal field is not finite or is
// zero (no direction to take).
std::optional<double> field_bearing_deg(const calibration::MagnetometerCalibration& calibration, double x_ut,
                                        double y_ut, double declination_deg = 0.0);

}  // namespace diddy::magnetometer
