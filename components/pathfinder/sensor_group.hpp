#pragma once
// The sensor values the pathfinder uses from one instant: everything measured at one utime.

#include <cstdint>
#include <optional>

namespace diddy::pathfinder {

struct SensorGroup {
    int64_t utime = 0;                           // microseconds, the samples' own time
    std::optional<double> bearing_deg;           // from a magnetometer
    std::optional<double> acceleration_x_mps2;   // from an accelerometer, body x (forward), signed

    bool complete() const { return bearing_deg.has_value() && acceleration_x_mps2.has_value(); }
};

}  // namespace diddy::pathfinder
