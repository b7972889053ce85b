#pragma once
// A magnetometer with no calibration configured (no calibration_file, no offset_ut) takes the
// raw field as it comes. That is right for the simulator's clean sensors, not for a real
// MAG3110 (its offset alone is up to +-100 uT) nor for the simulator's sensors = "xloborg":
// their hard iron outweighs the Earth's horizontal field (13.5 uT in Trondheim), so the bearing
// only sways a few degrees however the robot turns, and a pathfinder told to turn turns in
// circles. The raw field shows it from the first sample, the robot standing: the Earth's
// horizontal field alone has the strength of the place; shifted by hard iron, another.

#include <optional>
#include <string>

namespace diddy::magnetometer {

struct FieldStrength {
    double horizontal_field_ut = 13.5;  // the Earth's, where the robot drives
    double tolerance_factor = 2.0;      // within this factor of it: no sign of hard iron
};

// Why the raw horizontal field (x, y) says the compass needs calibrating, or nothing.
std::optional<std::string> hard_iron_sign(double x_ut, double y_ut, const FieldStrength& expected);

}  // namespace diddy::magnetometer
