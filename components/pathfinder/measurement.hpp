#pragma once
// One sensor measurement as the bus carries it (measurement_t without LCM), and the check
// that turns it into what the estimator uses, or says exactly why it cannot be used.
//
// Loads by description: magnetometer "bearing" (degrees, compass); accelerometer "x", "y",
// "z" (m/s^2, body frame, x forward) and "breaking" (0 or 1). The estimator uses "bearing"
// and "x"; "y", "z" and "breaking" are checked and then ignored.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace diddy::pathfinder {

struct Load {
    std::string description;
    double value = 0.0;
};

struct Reading {
    int64_t utime = 0;
    std::string sensor;
    int64_t seq = 0;
    std::vector<Load> loads;
};

// What one measurement contributes: a bearing, a forward acceleration, or both.
struct SensorSample {
    int64_t utime = 0;
    std::optional<double> bearing_deg;
    std::optional<double> acceleration_x_mps2;
};

struct MeasurementCheck {
    std::optional<SensorSample> sample;  // set when the measurement is usable
    std::string rejection;               // why not, otherwise
};

struct MeasurementLimits {
    // |x| above this is not a reading of this robot (the XLoBorg's range is +-8 g).
    double max_acceleration_mps2 = 100.0;
};

// Rejects: no loads, an unknown or repeated description, a non-finite value, an
// accelerometer measurement without "x", an implausible acceleration.
MeasurementCheck check_measurement(const Reading& reading, const MeasurementLimits& limits);

}  // namespace diddy::pathfinder
