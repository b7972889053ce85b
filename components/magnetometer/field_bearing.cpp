#include "field_bearing.hpp"

#include <diddy/bearing.hpp>

#include <cmath>
#include <numbers>

namespace diddy::magnetometer {

std::optional<double> field_bearing_deg(const calibration::MagnetometerCalibration& calibration, double x_ut,
                                        double y_ut, double declination_deg) {
    const auto [x, y] = calibration::calibrated_horizontal(calibration, x_ut, y_ut);
    if (!std::isfinite(x) || !std::isfinite(y) || (x == 0.0 && y == 0.0)) return std::nullopt;
    return diddy::wrap_bearing_deg(std::atan2(y, x) * 180.0 / std::numbers::pi + declination_deg);
}

}  // namespace diddy::magnetometer
