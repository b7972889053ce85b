#pragma once
// The check that turns one measurement into what the estimator uses, or says exactly why it
// cannot be used.
//
// Loads by description (diddy/load_names.hpp): magnetometer "bearing" (degrees, compass);
// accelerometer "x", "y", "z" (m/s^2, body frame, x forward) and "breaking" (0 or 1). The
// estimator uses "bearing" and "x"; "y", "z" and "breaking" are checked and then ignored.

#include "reading.hpp"
#include "sample.hpp"

#include <optional>
#include <string>

namespace diddy::pathfinder {

struct MeasurementCheck {
    std::optional<Sample> sample;  // set when the measurement is usable
    std::string rejection;         // why not, otherwise
};

struct MeasurementLimits {
    // |x| above this is not a reading of this robot (the XLoBorg's range is +-8 g).
    double max_acceleration_mps2 = 100.0;
};

// Rejects: no loads, an unknown or repeated description, a non-finite value, an
// accelerometer measurement without "x", an implausible acceleration.
MeasurementCheck check_measurement(const Reading& reading, const MeasurementLimits& limits);

}  // namespace diddy::pathfinder
