#pragma once
// What the estimate uses of the sensors' measurements at one instant: a bearing, a forward
// acceleration, or both. One measurement gives a sample; the grouper joins the samples of one
// utime into one (measurement_grouper.hpp).

#include <cstdint>
#include <optional>

namespace diddy::pathfinder {

struct Sample {
    int64_t utime = 0;                           // microseconds, the measurement's own time
    std::optional<double> bearing_deg;           // from a magnetometer
    std::optional<double> acceleration_x_mps2;   // from an accelerometer, body x (forward), signed

    bool complete() const { return bearing_deg.has_value() && acceleration_x_mps2.has_value(); }
};

}  // namespace diddy::pathfinder
