#include "hard_iron_sign.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace diddy::magnetometer {

std::optional<std::string> hard_iron_sign(double x_ut, double y_ut, const FieldStrength& expected) {
    const double strength = std::hypot(x_ut, y_ut);
    if (!std::isfinite(strength)) return std::nullopt;  // refused as unusable anyway
    const double low = expected.horizontal_field_ut / expected.tolerance_factor;
    const double high = expected.horizontal_field_ut * expected.tolerance_factor;
    if (strength >= low && strength <= high) return std::nullopt;
    std::ostringstream why;
    why.precision(1);
    why << std::fixed << "uncalibrated: no calibration_file and no offset_ut, and the raw horizontal field is "
        << strength << " uT, not about " << std::defaultfloat << std::setprecision(6) << expected.horizontal_field_ut
        << " uT (horizontal_field_ut): hard iron (a real MAG3110, or the simulator's sensors = \"xloborg\") makes "
           "the bearing meaningless, and a robot told to turn turns in circles; set calibration_file = "
           "\"calibration.toml\" in this magnetometer's table and run `diddy-ctl calibrate magnetometer`";
    return why.str();
}

}  // namespace diddy::magnetometer
